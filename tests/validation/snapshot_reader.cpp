// HDF5 snapshot reading for the validation checker; see snapshot_reader.hpp.
#include "snapshot_reader.hpp"

#include <hdf5.h>

#include <algorithm>
#include <cmath>
#include <regex>
#include <stdexcept>

namespace sphs::validation {

namespace {

[[noreturn]] void fail(const std::filesystem::path& path, const std::string& what) {
  throw std::runtime_error(path.string() + ": " + what);
}

std::vector<double> read_attribute(hid_t loc, const char* name) {
  std::vector<double> out;
  if (H5Aexists(loc, name) <= 0) return out;
  const hid_t a = H5Aopen(loc, name, H5P_DEFAULT);
  const hid_t space = H5Aget_space(a);
  const hssize_t n = H5Sget_simple_extent_npoints(space);
  out.resize(static_cast<std::size_t>(std::max<hssize_t>(n, 1)));
  if (H5Aread(a, H5T_NATIVE_DOUBLE, out.data()) < 0) out.clear();
  H5Sclose(space);
  H5Aclose(a);
  return out;
}

// Every string attribute of a group (fixed or variable length).
herr_t collect_string(hid_t loc, const char* name, const H5A_info_t*, void* data) {
  auto& map = *static_cast<std::map<std::string, std::string>*>(data);
  const hid_t a = H5Aopen(loc, name, H5P_DEFAULT);
  const hid_t type = H5Aget_type(a);
  if (H5Tget_class(type) == H5T_STRING) {
    if (H5Tis_variable_str(type) > 0) {
      char* value = nullptr;
      const hid_t memtype = H5Tcopy(H5T_C_S1);
      H5Tset_size(memtype, H5T_VARIABLE);
      if (H5Aread(a, memtype, &value) >= 0 && value != nullptr) {
        map[name] = value;
        H5free_memory(value);
      }
      H5Tclose(memtype);
    } else {
      const std::size_t size = H5Tget_size(type);
      std::string value(size, '\0');
      const hid_t memtype = H5Tcopy(H5T_C_S1);
      H5Tset_size(memtype, size);
      if (H5Aread(a, memtype, value.data()) >= 0) {
        value.erase(std::find(value.begin(), value.end(), '\0'), value.end());
        map[name] = value;
      }
      H5Tclose(memtype);
    }
  }
  H5Tclose(type);
  H5Aclose(a);
  return 0;
}

}  // namespace

const std::vector<double>& Snapshot::field(const std::string& name) const {
  const auto it = fields.find(name);
  if (it == fields.end()) fail(path, "no dataset /PartType0/" + name);
  return it->second;
}

std::vector<double> Snapshot::component(const std::string& name, int c) const {
  const std::vector<double>& all = field(name);
  std::vector<double> out(count);
  for (std::size_t i = 0; i < count; ++i) out[i] = all[3 * i + c];
  return out;
}

double Snapshot::parameter(const std::string& key, double fallback) const {
  const auto it = parameters.find(key);
  if (it == parameters.end()) return fallback;
  try {
    return std::stod(it->second);
  } catch (const std::exception&) {
    return fallback;
  }
}

Snapshot read_snapshot(const std::filesystem::path& path) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  Snapshot s;
  s.path = path;
  const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (file < 0) fail(path, "cannot open as HDF5");
  const hid_t header = H5Gopen2(file, "Header", H5P_DEFAULT);
  if (header < 0) fail(path, "no /Header");
  const std::vector<double> time = read_attribute(header, "Time");
  const std::vector<double> box = read_attribute(header, "BoxSize");
  const std::vector<double> dim = read_attribute(header, "Dimension");
  H5Gclose(header);
  if (time.empty() || box.empty()) fail(path, "/Header lacks Time or BoxSize");
  s.time = time[0];
  s.dimension = dim.empty() ? 3 : static_cast<int>(dim[0]);
  for (int d = 0; d < 3; ++d) s.box[d] = box.size() >= 3 ? box[d] : box[0];

  s.hydro_time = s.time;
  if (H5Lexists(file, "Cosmology", H5P_DEFAULT) > 0) {
    const hid_t c = H5Gopen2(file, "Cosmology", H5P_DEFAULT);
    auto value = [&](const char* name) {
      const std::vector<double> v = read_attribute(c, name);
      if (v.empty()) fail(path, std::string("/Cosmology lacks ") + name);
      return v[0];
    };
    s.scale_factor = value("Scale-factor");
    const double a0 = value("a_beg"), H0 = value("H0 [internal units]");
    const double Om = value("Omega_m"), OL = value("Omega_lambda"), Or = value("Omega_r"),
                 Ok = value("Omega_k"), w0 = value("w_0"), wa = value("w_a");
    H5Gclose(c);
    // integral da / (a^3 H) = integral dln a / (a^2 H), Simpson in ln a, with E(a) of
    // docs/cosmology.md "Background" (CPL dark energy, Linder 2003) written out here
    // rather than taken from physics/cosmology: the checker stays independent of the
    // code it checks.
    auto f = [&](double x) {
      const double a = std::exp(x);
      const double dark =
          OL * std::pow(a, -3.0 * (1.0 + w0 + wa)) * std::exp(-3.0 * wa * (1.0 - a));
      return 1.0 / (a * a * H0 *
                    std::sqrt(Or / (a * a * a * a) + Om / (a * a * a) + Ok / (a * a) + dark));
    };
    const int n = 4000;
    const double x0 = std::log(a0), h = (std::log(s.scale_factor) - x0) / n;
    double sum = f(x0) + f(x0 + n * h);
    for (int k = 1; k < n; ++k) sum += (k % 2 ? 4.0 : 2.0) * f(x0 + k * h);
    s.hydro_time = sum * h / 3.0;
  }
  const hid_t gas = H5Gopen2(file, "PartType0", H5P_DEFAULT);
  if (gas < 0) fail(path, "no /PartType0");
  for (const char* name :
       {"Coordinates", "Velocities", "Masses", "Density", "Pressure", "InternalEnergy", "Entropy",
        "ParticleIDs", "SmoothingLength", "TimeBin"}) {
    if (H5Lexists(gas, name, H5P_DEFAULT) <= 0) continue;
    const hid_t d = H5Dopen2(gas, name, H5P_DEFAULT);
    const hid_t space = H5Dget_space(d);
    const hssize_t n = H5Sget_simple_extent_npoints(space);
    std::vector<double> values(static_cast<std::size_t>(n));
    if (H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()) < 0)
      fail(path, std::string("cannot read /PartType0/") + name);
    hsize_t dims[2] = {0, 0};
    H5Sget_simple_extent_dims(space, dims, nullptr);
    s.count = static_cast<std::size_t>(dims[0]);
    s.fields[name] = std::move(values);
    H5Sclose(space);
    H5Dclose(d);
  }
  H5Gclose(gas);
  if (H5Lexists(file, "Parameters", H5P_DEFAULT) > 0) {
    const hid_t params = H5Gopen2(file, "Parameters", H5P_DEFAULT);
    H5Aiterate2(params, H5_INDEX_NAME, H5_ITER_NATIVE, nullptr, collect_string, &s.parameters);
    H5Gclose(params);
  }
  H5Fclose(file);
  return s;
}

std::vector<std::filesystem::path> list_snapshots(const std::filesystem::path& directory) {
  std::vector<std::filesystem::path> out;
  const std::regex pattern(R"(.*_[0-9]{4}\.hdf5)");
  if (!std::filesystem::is_directory(directory)) return out;
  for (const auto& entry : std::filesystem::directory_iterator(directory))
    if (std::regex_match(entry.path().filename().string(), pattern)) out.push_back(entry.path());
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace sphs::validation
