// The snapshot writer (conventions.md "Snapshots and initial conditions").
#include <yaml-cpp/yaml.h>

#include <array>
#include <cstdio>
#include <span>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "io/hdf5_util.hpp"
#include "io/safe_file.hpp"
#include "io/snapshot.hpp"
#include "io/swift_groups.hpp"
#include "io/unit_attributes.hpp"
#include "io/xdmf.hpp"

namespace sphs {
namespace io::testing {
namespace {
WriteHook g_write_hook = nullptr;
}
void set_write_hook(WriteHook hook) {
  g_write_hook = hook;
}
}  // namespace io::testing

namespace {

using io::H5Handle;

std::string numbered(const SnapshotMetadata& meta, const char* extension) {
  char digits[16];
  std::snprintf(digits, sizeof digits, "%04d", meta.number);
  return meta.basename + "_" + digits + extension;
}

// "Section:key" = value pairs of a YAML document (nested maps joined with ':').
void flatten_yaml(const YAML::Node& node, const std::string& prefix, KeyValues& out) {
  if (node.IsMap()) {
    for (const auto& kv : node)
      flatten_yaml(
          kv.second,
          prefix.empty() ? kv.first.as<std::string>() : prefix + ":" + kv.first.as<std::string>(),
          out);
  } else if (node.IsScalar()) {
    out.emplace_back(prefix, node.as<std::string>());
  } else if (node.IsNull()) {
    out.emplace_back(prefix, "");
  } else {
    YAML::Emitter e;
    e << YAML::Flow << node;
    out.emplace_back(prefix, e.c_str());
  }
}

class Writer {
 public:
  Writer(const SnapshotMetadata& meta, const std::filesystem::path& temp, std::string final_name)
      : meta_(meta), final_name_(std::move(final_name)) {
    file_ = H5Handle(H5Fcreate(temp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose);
    if (!file_.valid())
      throw InputError("output folder " + temp.parent_path().string() + ": cannot create " +
                       temp.filename().string());
  }

  void check(bool ok, const std::string& what) const {
    if (!ok)
      throw RunError("writing snapshot " + final_name_ + " failed at " + what +
                     " (disk full or I/O error?)");
  }

  H5Handle group(const char* name) {
    H5Handle g(H5Gcreate2(file_.get(), name, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose);
    check(g.valid(), std::string("group /") + name);
    return g;
  }

  // counts[k]: the particles of type k.
  void header(const std::array<std::size_t, 2>& counts) {
    const H5Handle h = group("Header");
    const hid_t g = h.get();
    const Box& box = meta_.box;
    std::vector<std::int64_t> this_file(6, 0);
    std::vector<std::uint32_t> total(6, 0), high(6, 0);
    for (std::size_t k = 0; k < counts.size(); ++k) {
      const std::size_t n = counts[k];
      this_file[k] = static_cast<std::int64_t>(n);
      total[k] = static_cast<std::uint32_t>(n & 0xffffffffu);
      high[k] = static_cast<std::uint32_t>(static_cast<std::uint64_t>(n) >> 32);
    }
    // SWIFT's forms: BoxSize three values, Time and Dimension 1-element arrays (its
    // scripts read attrs["BoxSize"][0], attrs["Time"][0]). yt reads these files through
    // scripts/sphs_yt.py (its GADGET frontend wants a scalar BoxSize).
    bool ok =
        io::write_attribute(g, "BoxSize", std::vector<double>(box.size.begin(), box.size.end()));
    ok = ok && io::write_attribute_int32_array(g, "Dimension", box.dimension);
    ok = ok && io::write_attribute_int64s(g, "NumPart_ThisFile", this_file);
    ok = ok && io::write_attribute_uint32s(g, "NumPart_Total", total);
    ok = ok && io::write_attribute_uint32s(g, "NumPart_Total_HighWord", high);
    ok = ok && io::write_attribute(g, "MassTable", std::vector<double>(6, 0.0));
    ok = ok && io::write_attribute(g, "NumFilesPerSnapshot", std::int32_t{1});
    ok = ok && io::write_attribute(g, "Time", std::vector<double>{meta_.time});
    ok = ok && io::write_attribute(g, "Scale-factor", std::vector<double>{meta_.scale_factor});
    if (!meta_.run_name.empty()) ok = ok && io::write_attribute(g, "RunName", meta_.run_name);
    // Non-cosmological: OmegaLambda = 0 makes yt's GADGET frontend switch cosmology off.
    ok = ok && io::write_attribute(g, "Redshift", 1.0 / meta_.scale_factor - 1.0);
    ok = ok && io::write_attribute(g, "Omega0", 0.0);
    ok = ok && io::write_attribute(g, "OmegaLambda", 0.0);
    ok = ok && io::write_attribute(g, "HubbleParam", 1.0);
    // Our InternalEnergy dataset holds u (not A), so a snapshot reads back as an IC.
    ok = ok && io::write_attribute(g, "Flag_Entropy_ICs", std::int32_t{0});
    check(ok, "/Header");
  }

  void units() {
    const H5Handle h = group("Units");
    const UnitFactors& u = meta_.units;
    bool ok = io::write_attribute(h.get(), "Unit mass in cgs (U_M)", std::vector<double>{u.mass});
    ok = ok &&
         io::write_attribute(h.get(), "Unit length in cgs (U_L)", std::vector<double>{u.length});
    ok = ok && io::write_attribute(h.get(), "Unit time in cgs (U_t)", std::vector<double>{u.time});
    ok = ok &&
         io::write_attribute(h.get(), "Unit current in cgs (U_I)", std::vector<double>{u.current});
    ok = ok && io::write_attribute(h.get(), "Unit temperature in cgs (U_T)",
                                   std::vector<double>{u.temperature});
    check(ok, "/Units");
  }

  void parameters() {
    KeyValues all = meta_.parameters;
    if (!meta_.parameters_yaml.empty()) {
      try {
        flatten_yaml(YAML::Load(meta_.parameters_yaml), "", all);
      } catch (const YAML::Exception& e) {
        throw InputError("snapshot " + final_name_ +
                         ": used-parameters YAML does not parse: " + e.what());
      }
    }
    const H5Handle h = group("Parameters");
    bool ok = true;
    for (const auto& [key, value] : all) ok = ok && io::write_attribute(h.get(), key, value);
    check(ok, "/Parameters");
  }

  void code() {
    const H5Handle h = group("Code");
    bool ok = io::write_attribute(h.get(), "Code", std::string("sphs"));
    for (const auto& [key, value] : meta_.code) ok = ok && io::write_attribute(h.get(), key, value);
    check(ok, "/Code");
    check(io::write_swift_groups(file_.get(), meta_), "SWIFT's groups (/HydroScheme ...)");
    if (meta_.cosmology.empty()) return;
    const H5Handle c = group("Cosmology");
    ok = io::write_attribute(c.get(), "Cosmological run", std::int32_t{1});
    for (const auto& [key, value] : meta_.cosmology)
      ok = ok && io::write_attribute(c.get(), key, value);
    check(ok, "/Cosmology");
  }

  // One dataset of the current particle group; `data` is row-major n x columns in
  // memory type `type`.
  void dataset(hid_t group, const std::string& name, hid_t type, const void* data, std::size_t n,
               int columns, const char* xdmf_type, int precision) {
    const std::string where = "/" + groups_.back().name + "/" + name;
    const H5Handle d = io::write_dataset(group, name, type, data, n, columns);
    check(d.valid(), "dataset " + where);
    check(io::write_unit_attributes(d.get(), io::unit_dimensions(name, meta_.gamma), meta_.units,
                                    meta_.scale_factor, !meta_.cosmology.empty()),
          "unit attributes of " + where);
    groups_.back().datasets.push_back({name, columns, xdmf_type, precision});
    // SWIFT's plural name for the same data (one copy: a hard link).
    if (const std::string swift = io::swift_dataset_name(name); !swift.empty())
      check(
          H5Lcreate_hard(group, name.c_str(), group, swift.c_str(), H5P_DEFAULT, H5P_DEFAULT) >= 0,
          "dataset /" + groups_.back().name + "/" + swift);
    if (io::testing::g_write_hook != nullptr) io::testing::g_write_hook(name.c_str());
  }

  // Field column(s) -> row-major doubles; vectors always 3 columns (zeros beyond dimension).
  void field(hid_t group, const ParticleData& gas, Field f, const std::string& name) {
    if (!gas.has(f)) return;
    const std::size_t n = gas.size();
    const int nc = components_of(f);
    std::vector<double> rows(n * nc, 0.0);
    const int used = nc == 3 ? meta_.box.dimension : nc;
    for (int c = 0; c < used; ++c) {
      const double* col = gas.column(f, c);
      for (std::size_t i = 0; i < n; ++i) rows[i * nc + c] = col[i];
    }
    dataset(group, name, H5T_NATIVE_DOUBLE, rows.data(), n, nc, "Float", 8);
  }

  void particles(const ParticleData& gas, std::span<const double> internal_energy) {
    const H5Handle h = group("PartType0");
    groups_.push_back({"PartType0", gas.size(), {}});
    const hid_t g = h.get();
    const std::size_t n = gas.size();
    field(g, gas, Field::position, "Coordinates");
    field(g, gas, Field::velocity, "Velocities");
    field(g, gas, Field::mass, "Masses");
    dataset(g, "ParticleIDs", H5T_NATIVE_INT64, gas.id(), n, 1, "Int", 8);
    field(g, gas, Field::smoothing_length, "SmoothingLength");
    swift_smoothing_lengths(g, gas);
    if (!internal_energy.empty()) {
      if (internal_energy.size() != n)
        throw RunError("snapshot " + final_name_ + ": internal energy array has " +
                       std::to_string(internal_energy.size()) + " values for " + std::to_string(n) +
                       " particles");
      dataset(g, "InternalEnergy", H5T_NATIVE_DOUBLE, internal_energy.data(), n, 1, "Float", 8);
    }
    field(g, gas, Field::density, "Density");
    field(g, gas, Field::pressure, "Pressure");
    field(g, gas, Field::entropy, "Entropy");
    field(g, gas, Field::acceleration, "Acceleration");
    field(g, gas, Field::viscosity_alpha, "ViscosityAlpha");
    field(g, gas, Field::radiated_energy, "RadiatedEnergies");
    gravity_fields(g, gas);
    dataset(g, "TimeBin", H5T_NATIVE_INT8, gas.time_bin(), n, 1, "Char", 1);
  }

  // SWIFT's h = H / gamma_K: a dataset of its own, since SWIFT's scripts and readers
  // take SmoothingLengths for their h (our SmoothingLength is the support radius H).
  void swift_smoothing_lengths(hid_t g, const ParticleData& gas) {
    if (!(meta_.kernel_gamma > 0.0) || !gas.has(Field::smoothing_length)) return;
    std::vector<double> h(gas.size());
    const double* H = gas.column(Field::smoothing_length);
    for (std::size_t i = 0; i < h.size(); ++i) h[i] = H[i] / meta_.kernel_gamma;
    dataset(g, "SmoothingLengths", H5T_NATIVE_DOUBLE, h.data(), h.size(), 1, "Float", 8);
  }

  // Self-gravity's potential (also as SWIFT's name, Potentials) and acceleration.
  void gravity_fields(hid_t g, const ParticleData& p) {
    if (!p.has(Field::potential)) return;
    field(g, p, Field::potential, "Potential");
    check(H5Lcreate_hard(g, "Potential", g, "Potentials", H5P_DEFAULT, H5P_DEFAULT) >= 0,
          "dataset /" + groups_.back().name + "/Potentials");
    // Tree and, in periodic boxes, mesh: the total.
    const std::size_t n = p.size();
    std::vector<double> rows(n * 3, 0.0);
    for (int c = 0; c < 3; ++c) {
      const double* tree = p.column(Field::gravity_acceleration, c);
      const double* mesh =
          p.has(Field::mesh_acceleration) ? p.column(Field::mesh_acceleration, c) : nullptr;
      for (std::size_t i = 0; i < n; ++i) rows[i * 3 + c] = tree[i] + (mesh ? mesh[i] : 0.0);
    }
    dataset(g, "GravitationalAcceleration", H5T_NATIVE_DOUBLE, rows.data(), n, 3, "Float", 8);
  }

  // /PartType1: collisionless particles (SWIFT's dark matter datasets).
  void dark_matter(const ParticleData& dm) {
    const H5Handle h = group("PartType1");
    groups_.push_back({"PartType1", dm.size(), {}});
    const hid_t g = h.get();
    const std::size_t n = dm.size();
    field(g, dm, Field::position, "Coordinates");
    field(g, dm, Field::velocity, "Velocities");
    field(g, dm, Field::mass, "Masses");
    dataset(g, "ParticleIDs", H5T_NATIVE_INT64, dm.id(), n, 1, "Int", 8);
    gravity_fields(g, dm);
    dataset(g, "TimeBin", H5T_NATIVE_INT8, dm.time_bin(), n, 1, "Char", 1);
  }

  // Closing flushes: a full disk often shows up only here.
  void close() { check(file_.reset(), "closing the file"); }

  const std::vector<io::XdmfGroup>& written() const { return groups_; }

 private:
  const SnapshotMetadata& meta_;
  std::string final_name_;
  H5Handle file_;
  std::vector<io::XdmfGroup> groups_;
};

}  // namespace

std::filesystem::path snapshot_path(const SnapshotMetadata& meta) {
  if (!meta.exact_path.empty()) return meta.exact_path;
  return meta.subdir / numbered(meta, ".hdf5");
}
std::filesystem::path xdmf_path(const SnapshotMetadata& meta) {
  if (!meta.exact_path.empty())
    return std::filesystem::path(meta.exact_path).replace_extension(".xmf");
  return meta.subdir / numbered(meta, ".xmf");
}

namespace {

// The gas group is written whenever there is gas or nothing else (a file with no
// particles at all still has its PartType0, as before species existed).
std::filesystem::path write_species(const SnapshotMetadata& meta, const ParticleData& gas,
                                    const ParticleData* dark_matter,
                                    std::span<const double> internal_energy) {
  io::silence_hdf5_errors();
  const std::filesystem::path final_path = snapshot_path(meta);
  io::ensure_writable_folder(final_path.parent_path());
  const std::size_t n_dm = dark_matter ? dark_matter->size() : 0;
  std::vector<io::XdmfGroup> written;
  {
    io::SafeFile out(final_path);
    Writer w(meta, out.temp_path(), final_path.string());
    w.header({gas.size(), n_dm});
    w.units();
    w.parameters();
    w.code();
    if (gas.size() > 0 || n_dm == 0) w.particles(gas, internal_energy);
    if (n_dm > 0) w.dark_matter(*dark_matter);
    w.close();
    out.commit();
    written = w.written();
  }
  if (meta.write_xdmf)
    io::write_text_file(xdmf_path(meta),
                        io::xdmf_text(final_path.filename().string(), meta.time, written));
  return final_path;
}

}  // namespace

std::filesystem::path write_snapshot(const SnapshotMetadata& meta, const ParticleData& gas,
                                     std::span<const double> internal_energy) {
  return write_species(meta, gas, nullptr, internal_energy);
}

std::filesystem::path write_snapshot(const SnapshotMetadata& meta, const ParticleSet& particles,
                                     std::span<const double> internal_energy) {
  return write_species(meta, particles.gas(), &particles.dark_matter(), internal_energy);
}

}  // namespace sphs
