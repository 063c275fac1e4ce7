// Minimal reader of sphs/SWIFT/GADGET HDF5 snapshots for the validation
// checker (conventions.md "Snapshots"): /Header Time, BoxSize, Dimension;
// /PartType0 datasets as doubles; /Parameters string attributes. Independent of
// engine/io on purpose (the checker validates what the engine wrote).
#pragma once

#include <array>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace sphs::validation {

struct Snapshot {
  std::filesystem::path path;
  double time = 0.0;
  // Comoving runs (a /Cosmology group): the scale factor, and the time of the primed
  // variables, integral dt/a^2 from a_begin, in which a gamma = 5/3 gas follows the
  // ordinary solutions (docs/cosmology.md "Comoving hydrodynamics"); otherwise 1 and time.
  double scale_factor = 1.0;
  double hydro_time = 0.0;
  int dimension = 3;
  std::array<double, 3> box{1.0, 1.0, 1.0};
  std::size_t count = 0;
  std::map<std::string, std::vector<double>> fields;  // N or N*3 (row-major) values
  std::map<std::string, std::string> parameters;      // "Section:key" -> text

  // A field's values (throws std::runtime_error naming the file if missing).
  const std::vector<double>& field(const std::string& name) const;
  // Component c of an N x 3 field.
  std::vector<double> component(const std::string& name, int c) const;
  // A parameter as a number, or `fallback` if absent.
  double parameter(const std::string& key, double fallback) const;
};

// Reads one snapshot (throws std::runtime_error with the file name on failure).
Snapshot read_snapshot(const std::filesystem::path& path);
// Every <name>_NNNN.hdf5 in `directory`, sorted by name.
std::vector<std::filesystem::path> list_snapshots(const std::filesystem::path& directory);

}  // namespace sphs::validation
