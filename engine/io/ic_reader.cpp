// GADGET/SWIFT HDF5 initial conditions -> InitialConditions (docs/conventions.md
// "Snapshots and initial conditions").
#include <array>
#include <cmath>
#include <fstream>
#include <initializer_list>
#include <optional>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "io/hdf5_util.hpp"
#include "io/initial_conditions.hpp"

namespace sphs {
namespace {

using io::H5Handle;

class IcReader {
 public:
  explicit IcReader(const std::filesystem::path& path) : path_(path.string()) {}

  [[noreturn]] void fail(const std::string& what) const { throw InputError(path_ + ": " + what); }

  void open() {
    io::silence_hdf5_errors();
    std::ifstream probe(path_, std::ios::binary);
    if (!probe) fail("cannot open initial conditions file");
    if (H5Fis_hdf5(path_.c_str()) <= 0) fail("not an HDF5 file");
    file_ = H5Handle(H5Fopen(path_.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
    // The signature is there but the superblock/EOF check failed: a cut-off copy.
    if (!file_.valid()) fail("truncated or corrupt HDF5 file (cannot open)");
  }

  hid_t file() const { return file_.get(); }

  H5Handle open_group(const std::string& name) const {
    if (!io::has_link(file(), name)) fail("missing group /" + name);
    H5Handle g(H5Gopen2(file(), name.c_str(), H5P_DEFAULT), H5Gclose);
    if (!g.valid()) fail("cannot open group /" + name + " (truncated or corrupt file?)");
    return g;
  }

  // First of `names` present in `group`, or nullopt.
  static std::optional<std::string> find(hid_t group, std::initializer_list<const char*> names) {
    for (const char* n : names)
      if (io::has_link(group, n)) return std::string(n);
    return std::nullopt;
  }

  // Opens /<type group>/<name> and checks it is n values (columns == 1: shape (n)
  // or (n, 1)) or n x columns of a numeric type.
  H5Handle open_checked(hid_t group, const std::string& name, std::size_t n, int columns,
                        int type) const {
    const std::string where = "dataset /PartType" + std::to_string(type) + "/" + name;
    H5Handle dset(H5Dopen2(group, name.c_str(), H5P_DEFAULT), H5Dclose);
    if (!dset.valid()) fail("cannot open " + where + " (truncated or corrupt file?)");
    H5Handle space(H5Dget_space(dset.get()), H5Sclose);
    const int rank = H5Sget_simple_extent_ndims(space.get());
    hsize_t dims[H5S_MAX_RANK] = {};
    if (rank < 1 || rank > 2 || H5Sget_simple_extent_dims(space.get(), dims, nullptr) < 0)
      fail(where + " has rank " + std::to_string(rank) + ", expected " +
           (columns == 1 ? "1 (N)" : "2 (N x " + std::to_string(columns) + ")"));
    const hsize_t ncol = rank == 2 ? dims[1] : 1;
    if (static_cast<int>(ncol) != columns || (columns > 1 && rank != 2))
      fail(where + " has shape " + shape_text(rank, dims) + ", expected (N" +
           (columns == 1 ? std::string(")") : ", " + std::to_string(columns) + ")"));
    if (dims[0] != n)
      fail(where + " has " + std::to_string(dims[0]) + " rows but Header/NumPart_ThisFile[" +
           std::to_string(type) + "] = " + std::to_string(n));
    H5Handle ftype(H5Dget_type(dset.get()), H5Tclose);
    const H5T_class_t cls = H5Tget_class(ftype.get());
    if (cls != H5T_FLOAT && cls != H5T_INTEGER) fail(where + " is not numeric");
    return dset;
  }

  // Row-major doubles (HDF5 converts float32 and integer files).
  std::vector<double> read_doubles(hid_t group, const std::string& name, std::size_t n, int columns,
                                   int type = 0) const {
    const H5Handle dset = open_checked(group, name, n, columns, type);
    std::vector<double> out(n * columns);
    if (!out.empty() &&
        H5Dread(dset.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()) < 0)
      fail("cannot read dataset /PartType" + std::to_string(type) + "/" + name +
           " (truncated or corrupt file?)");
    return out;
  }

  std::vector<std::int64_t> read_ids(hid_t group, std::size_t n, int type = 0) const {
    const std::string where = "/PartType" + std::to_string(type) + "/ParticleIDs";
    if (!io::has_link(group, "ParticleIDs")) fail("missing dataset " + where);
    const H5Handle dset = open_checked(group, "ParticleIDs", n, 1, type);
    std::vector<std::int64_t> out(n);
    if (n > 0 &&
        H5Dread(dset.get(), H5T_NATIVE_INT64, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()) < 0)
      fail("cannot read dataset " + where + " (truncated or corrupt file?)");
    return out;
  }

 private:
  static std::string shape_text(int rank, const hsize_t* dims) {
    std::string s = "(";
    for (int r = 0; r < rank; ++r) s += (r ? ", " : "") + std::to_string(dims[r]);
    return s + ")";
  }

  std::string path_;
  H5Handle file_;
};

// Particle count of `type` from NumPart_ThisFile (preferred) or NumPart_Total
// (+ HighWord << 32, GADGET's split of 64-bit counts); 0 for a type the arrays do
// not reach.
std::size_t type_count(const IcReader& r, hid_t header, int type) {
  const auto k = static_cast<std::size_t>(type);
  const std::string t = std::to_string(type);
  const auto total = io::read_attribute_int64s(header, "NumPart_Total");
  const auto high = io::read_attribute_int64s(header, "NumPart_Total_HighWord");
  const auto this_file = io::read_attribute_int64s(header, "NumPart_ThisFile");
  if (!total && !this_file) r.fail("missing attribute Header/NumPart_Total");
  std::optional<std::int64_t> n_total;
  if (total) {
    if (total->empty()) r.fail("attribute Header/NumPart_Total is empty");
    std::int64_t n = k < total->size() ? (*total)[k] & 0xffffffffLL : 0;
    if (high && k < high->size()) n += (*high)[k] << 32;
    n_total = n;
  }
  std::int64_t n = n_total.value_or(0);
  if (this_file) {
    if (this_file->empty()) r.fail("attribute Header/NumPart_ThisFile is empty");
    const std::int64_t here = k < this_file->size() ? (*this_file)[k] : 0;
    if (n_total && here != *n_total)
      r.fail("Header/NumPart_ThisFile[" + t + "] = " + std::to_string(here) +
             " differs from Header/NumPart_Total[" + t + "] = " + std::to_string(*n_total) +
             " (multi-file ICs are not supported; merge them first)");
    n = here;
  }
  if (n < 0) r.fail("Header/NumPart_Total[" + t + "] is negative");
  return static_cast<std::size_t>(n);
}

// The particle types sphs evolves: gas and dark matter. Others are refused rather
// than silently dropped.
void check_types(const IcReader& r, hid_t header) {
  const char* names[6] = {"gas", "dark matter", "PartType2", "PartType3", "stars", "black holes"};
  for (int type = 2; type < 6; ++type)
    if (type_count(r, header, type) > 0)
      r.fail("Header/NumPart_ThisFile[" + std::to_string(type) +
             "] = " + std::to_string(type_count(r, header, type)) + " (" + names[type] +
             "): sphs reads gas (PartType0) and dark matter (PartType1) only");
}

// /PartType1: collisionless particles; Masses or Header/MassTable[1].
void read_dark_matter(const IcReader& r, hid_t header, std::size_t n, int dim, ParticleData& dm);

int header_dimension(const IcReader& r, hid_t header) {
  if (!io::has_attribute(header, "Dimension")) return 3;  // SWIFT's default
  const auto d = io::read_attribute_int64s(header, "Dimension");
  if (!d || d->size() != 1 || (*d)[0] < 1 || (*d)[0] > 3)
    r.fail("attribute Header/Dimension is not one integer 1, 2 or 3");
  return static_cast<int>((*d)[0]);
}

void read_header(const IcReader& r, hid_t header, const Box& expected, InitialConditions& ic) {
  if (const auto files = io::read_attribute_int64s(header, "NumFilesPerSnapshot");
      files && !files->empty() && (*files)[0] != 1)
    r.fail("Header/NumFilesPerSnapshot = " + std::to_string((*files)[0]) +
           " (only single-file ICs are supported)");

  const int dimension = header_dimension(r, header);
  if (dimension != expected.dimension)
    r.fail("Header/Dimension = " + std::to_string(dimension) + " but the run is " +
           std::to_string(expected.dimension) + "D");

  const auto box = io::read_attribute_doubles(header, "BoxSize");
  if (!box) r.fail("missing attribute Header/BoxSize");
  ic.box = expected;
  if (box->size() == 1) {
    ic.box.size = {(*box)[0], (*box)[0], (*box)[0]};
  } else if (box->size() == 3) {
    ic.box.size = {(*box)[0], (*box)[1], (*box)[2]};
  } else {
    r.fail("attribute Header/BoxSize has " + std::to_string(box->size()) +
           " values, expected 1 or 3");
  }
  for (int d = 0; d < dimension; ++d)
    if (!(ic.box.size[d] > 0) || !std::isfinite(ic.box.size[d]))
      r.fail("Header/BoxSize[" + std::to_string(d) + "] = " + std::to_string(ic.box.size[d]) +
             " must be a positive finite length");

  if (const auto flag = io::read_attribute_int64s(header, "Flag_Entropy_ICs");
      flag && !flag->empty())
    ic.entropy_flag = (*flag)[0] != 0;
  if (const auto t = io::read_attribute_doubles(header, "Time"); t && t->size() == 1)
    ic.time = (*t)[0];
}

void copy_column(ParticleData& gas, Field f, const std::vector<double>& values, int columns,
                 int used_columns) {
  const std::size_t n = gas.size();
  for (int c = 0; c < used_columns; ++c) {
    double* col = gas.column(f, c);
    for (std::size_t i = 0; i < n; ++i) col[i] = values[i * columns + c];
  }
  // Unused dimensions are zero in memory whatever the file holds (SWIFT ignores them).
  for (int c = used_columns; c < components_of(f); ++c) {
    double* col = gas.column(f, c);
    for (std::size_t i = 0; i < n; ++i) col[i] = 0.0;
  }
}

}  // namespace

int initial_conditions_dimension(const std::filesystem::path& path) {
  IcReader r(path);
  r.open();
  const H5Handle header = r.open_group("Header");
  return header_dimension(r, header.get());
}

std::size_t initial_conditions_particle_count(const std::filesystem::path& path) {
  IcReader r(path);
  r.open();
  const H5Handle header = r.open_group("Header");
  return type_count(r, header.get(), 0);
}

InitialConditions read_initial_conditions(const std::filesystem::path& path, const Box& expected,
                                          const FieldSet& fields) {
  IcReader r(path);
  r.open();
  InitialConditions ic;
  ic.source = path.string();

  const H5Handle header = r.open_group("Header");
  read_header(r, header.get(), expected, ic);
  check_types(r, header.get());
  const int dim = expected.dimension;
  const std::size_t n_dm = type_count(r, header.get(), 1);
  if (n_dm > 0) read_dark_matter(r, header.get(), n_dm, dim, ic.dark_matter);
  const std::size_t n = type_count(r, header.get(), 0);
  FieldSet active = fields;
  active.add({Field::position, Field::velocity, Field::mass, Field::smoothing_length,
              Field::entropy, Field::density});
  ic.gas = ParticleData(n, active);
  // A file of dark matter alone needs no PartType0 group.
  if (n == 0 && n_dm > 0 && !io::has_link(r.file(), "PartType0")) return ic;
  const H5Handle gas = r.open_group("PartType0");
  const hid_t g = gas.get();

  auto require = [&](std::initializer_list<const char*> names) {
    const auto name = IcReader::find(g, names);
    if (!name) r.fail(std::string("missing dataset /PartType0/") + *names.begin());
    return *name;
  };

  copy_column(ic.gas, Field::position, r.read_doubles(g, require({"Coordinates"}), n, 3), 3, dim);
  copy_column(ic.gas, Field::velocity, r.read_doubles(g, require({"Velocities"}), n, 3), 3, dim);
  const std::vector<std::int64_t> ids = r.read_ids(g, n);
  std::copy(ids.begin(), ids.end(), ic.gas.id());

  if (const auto name = IcReader::find(g, {"Masses"})) {
    copy_column(ic.gas, Field::mass, r.read_doubles(g, *name, n, 1), 1, 1);
  } else {
    // GADGET: equal-mass types give their mass in MassTable instead of a dataset.
    const auto table = io::read_attribute_doubles(header.get(), "MassTable");
    if (!table || table->empty() || !((*table)[0] > 0))
      r.fail("missing dataset /PartType0/Masses (and Header/MassTable[0] is not > 0)");
    double* m = ic.gas.column(Field::mass);
    for (std::size_t i = 0; i < n; ++i) m[i] = (*table)[0];
  }

  if (const auto name = IcReader::find(g, {"InternalEnergy", "InternalEnergies"})) {
    // Holds u, or A when Flag_Entropy_ICs = 1 (GADGET convention).
    copy_column(ic.gas, Field::entropy, r.read_doubles(g, *name, n, 1), 1, 1);
  } else if (const auto ent = IcReader::find(g, {"Entropy", "Entropies"})) {
    copy_column(ic.gas, Field::entropy, r.read_doubles(g, *ent, n, 1), 1, 1);
    ic.entropy_flag = true;
  } else {
    r.fail("missing dataset /PartType0/InternalEnergy");
  }

  if (const auto name = IcReader::find(g, {"SmoothingLength", "SmoothingLengths"})) {
    copy_column(ic.gas, Field::smoothing_length, r.read_doubles(g, *name, n, 1), 1, 1);
    const double* H = ic.gas.column(Field::smoothing_length);
    ic.smoothing_length_given = true;
    for (std::size_t i = 0; i < n; ++i)
      if (!(H[i] > 0)) ic.smoothing_length_given = false;
  }
  if (const auto name = IcReader::find(g, {"Density", "Densities"}))
    copy_column(ic.gas, Field::density, r.read_doubles(g, *name, n, 1), 1, 1);
  return ic;
}

namespace {

void read_dark_matter(const IcReader& r, hid_t header, std::size_t n, int dim, ParticleData& dm) {
  const H5Handle group = r.open_group("PartType1");
  const hid_t g = group.get();
  dm = ParticleData(n, collisionless_fields());
  for (const char* name : {"Coordinates", "Velocities"})
    if (!io::has_link(g, name)) r.fail(std::string("missing dataset /PartType1/") + name);
  copy_column(dm, Field::position, r.read_doubles(g, "Coordinates", n, 3, 1), 3, dim);
  copy_column(dm, Field::velocity, r.read_doubles(g, "Velocities", n, 3, 1), 3, dim);
  const std::vector<std::int64_t> ids = r.read_ids(g, n, 1);
  std::copy(ids.begin(), ids.end(), dm.id());
  if (io::has_link(g, "Masses")) {
    copy_column(dm, Field::mass, r.read_doubles(g, "Masses", n, 1, 1), 1, 1);
  } else {
    const auto table = io::read_attribute_doubles(header, "MassTable");
    if (!table || table->size() < 2 || !((*table)[1] > 0))
      r.fail("missing dataset /PartType1/Masses (and Header/MassTable[1] is not > 0)");
    std::fill_n(dm.column(Field::mass), n, (*table)[1]);
  }
}

}  // namespace

}  // namespace sphs
