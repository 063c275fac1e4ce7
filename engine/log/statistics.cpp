#include "log/statistics.hpp"

#include <fmt/format.h>

#include <cerrno>
#include <cstring>

#include "core/error.hpp"

namespace sphs {

namespace {

// Long-double sums over particles in index order, species after species.
struct Sums {
  long double kinetic = 0, internal = 0, potential = 0, mass = 0, radiated = 0;
  long double p[3] = {0, 0, 0}, l[3] = {0, 0, 0};

  void add(const ParticleData& part, const std::array<double, 3>& centre,
           const double* internal_energy, const double* potential_energy) {
    const std::size_t n = part.size();
    if (n == 0) return;
    const double* m = part.column(Field::mass);
    const double* x[3] = {part.column(Field::position, 0), part.column(Field::position, 1),
                          part.column(Field::position, 2)};
    const double* v[3] = {part.column(Field::velocity, 0), part.column(Field::velocity, 1),
                          part.column(Field::velocity, 2)};
    // Self-gravity: (1/2) sum m phi (each pair once; phi of the particle's last force).
    const double* phi = part.has(Field::potential) ? part.column(Field::potential) : nullptr;
    // Radiative cooling: the energy each particle has radiated.
    const double* rad =
        part.has(Field::radiated_energy) ? part.column(Field::radiated_energy) : nullptr;
    // An external potential: sum m phi_ext (its value at the particle's last force).
    const double* ext =
        part.has(Field::external_potential) ? part.column(Field::external_potential) : nullptr;
    for (std::size_t i = 0; i < n; ++i) {
      if (phi) potential += 0.5L * m[i] * phi[i];
      if (ext) potential += static_cast<long double>(m[i]) * ext[i];
      if (rad) radiated += rad[i];
      const double r[3] = {x[0][i] - centre[0], x[1][i] - centre[1], x[2][i] - centre[2]};
      const double u[3] = {v[0][i], v[1][i], v[2][i]};
      mass += m[i];
      kinetic += 0.5 * m[i] * (u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
      if (internal_energy) internal += m[i] * internal_energy[i];
      if (potential_energy) potential += potential_energy[i];
      for (int d = 0; d < 3; ++d) p[d] += m[i] * u[d];
      l[0] += m[i] * (r[1] * u[2] - r[2] * u[1]);
      l[1] += m[i] * (r[2] * u[0] - r[0] * u[2]);
      l[2] += m[i] * (r[0] * u[1] - r[1] * u[0]);
    }
  }

  GlobalStatistics result() const {
    GlobalStatistics s;
    s.kinetic_energy = static_cast<double>(kinetic);
    s.internal_energy = static_cast<double>(internal);
    s.potential_energy = static_cast<double>(potential);
    s.total_energy = static_cast<double>(kinetic + internal + potential);
    for (int d = 0; d < 3; ++d) {
      s.momentum[d] = static_cast<double>(p[d]);
      s.angular_momentum[d] = static_cast<double>(l[d]);
    }
    s.mass = static_cast<double>(mass);
    s.radiated_energy = static_cast<double>(radiated);
    return s;
  }
};

}  // namespace

GlobalStatistics compute_statistics(const ParticleData& gas, const std::array<double, 3>& centre,
                                    const double* internal_energy, const double* potential_energy) {
  Sums sums;
  sums.add(gas, centre, internal_energy, potential_energy);
  return sums.result();
}

GlobalStatistics compute_statistics(const ParticleSet& particles,
                                    const std::array<double, 3>& centre,
                                    const double* internal_energy) {
  Sums sums;
  sums.add(particles.gas(), centre, internal_energy, nullptr);
  for (Species s : all_species())
    if (s != Species::gas) sums.add(particles[s], centre, nullptr, nullptr);
  return sums.result();
}

StatisticsFile::StatisticsFile(const std::filesystem::path& file, const UnitSystem& u, bool append,
                               bool comoving, bool radiated)
    : file_(file), comoving_(comoving), radiated_(radiated) {
  std::error_code ec;
  const bool continuing = append && std::filesystem::exists(file, ec);
  if (file.has_parent_path()) std::filesystem::create_directories(file.parent_path(), ec);
  out_ = std::fopen(file.c_str(), continuing ? "a" : "w");
  if (!out_)
    throw InputError(file.string() + ": cannot write the statistics file (" + std::strerror(errno) +
                     ")");
  if (continuing) return;
  const std::string header = fmt::format(
      "# sphs statistics. Internal units in cgs: mass {:.9g} g, length {:.9g} cm, time {:.9g} s, "
      "energy {:.9g} erg\n"
      "# angular momentum about the box centre\n"
      "# {:>22} {:>24} {:>24} {:>24} {:>24} {:>24} {:>24} {:>24} {:>24} {:>24} {:>24} {:>24}\n"
      "# {:>22} {:>24} {:>24} {:>24} {:>24} {:>24} {:>24} {:>24} {:>24} {:>24} {:>24} {:>24}\n",
      u.mass(), u.length(), u.time(), u.energy(), "time", "E_kin", "E_int", "E_pot", "E_tot", "p_x",
      "p_y", "p_z", "L_x", "L_y", "L_z", "mass", "[T]", "[M L^2 T^-2]", "[M L^2 T^-2]",
      "[M L^2 T^-2]", "[M L^2 T^-2]", "[M L T^-1]", "[M L T^-1]", "[M L T^-1]", "[M L^2 T^-1]",
      "[M L^2 T^-1]", "[M L^2 T^-1]", "[M]");
  std::string text = header;
  // More columns at the ends of the header's last two lines (names, units).
  auto add_column = [&text](const char* name, const char* unit) {
    const std::size_t names = text.rfind("\n", text.size() - 2);
    text.insert(names, fmt::format(" {:>24}", name));
    text.insert(text.size() - 1, fmt::format(" {:>24}", unit));
  };
  if (radiated_) add_column("E_rad", "[M L^2 T^-2]");
  if (comoving_) {
    add_column("a", "[-]");
    add_column("z", "[-]");
  }
  std::fputs(text.c_str(), out_);
  std::fflush(out_);
}

StatisticsFile::~StatisticsFile() {
  if (out_) std::fclose(out_);
}

void StatisticsFile::write(double time, const GlobalStatistics& s, double scale_factor) {
  // One formatted line, one fputs, one flush: a crash can cut at most the line being written.
  std::string line = fmt::format(
      "  {:>22.15e} {:>24.16e} {:>24.16e} {:>24.16e} {:>24.16e} {:>24.16e} {:>24.16e} "
      "{:>24.16e} {:>24.16e} {:>24.16e} {:>24.16e} {:>24.16e}\n",
      time, s.kinetic_energy, s.internal_energy, s.potential_energy, s.total_energy, s.momentum[0],
      s.momentum[1], s.momentum[2], s.angular_momentum[0], s.angular_momentum[1],
      s.angular_momentum[2], s.mass);
  if (radiated_) line.insert(line.size() - 1, fmt::format(" {:>24.16e}", s.radiated_energy));
  if (comoving_)
    line.insert(line.size() - 1,
                fmt::format(" {:>24.16e} {:>24.16e}", scale_factor, 1.0 / scale_factor - 1.0));
  if (std::fputs(line.c_str(), out_) < 0 || std::fflush(out_) != 0)
    throw RunError(file_.string() + ": writing the statistics file failed (" +
                   std::strerror(errno) + ")");
}

}  // namespace sphs
