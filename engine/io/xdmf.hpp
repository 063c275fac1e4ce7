// XDMF 3 sidecar for one snapshot: one Uniform grid per particle type with
// Polyvertex topology, geometry from /PartType<n>/Coordinates and one Attribute per
// dataset, all pointing into the HDF5 file (relative name, so the pair can be moved).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace sphs::io {

struct XdmfDataset {
  std::string name;                   // dataset name under the group
  int columns = 1;                    // 1: Scalar, 3: Vector
  const char* number_type = "Float";  // Float | Int | Char
  int precision = 8;                  // bytes
};

struct XdmfGroup {
  std::string name;  // PartType0, PartType1, ...
  std::size_t n = 0;
  std::vector<XdmfDataset> datasets;
};

std::string xdmf_text(const std::string& hdf5_file_name, double time,
                      const std::vector<XdmfGroup>& groups);

}  // namespace sphs::io
