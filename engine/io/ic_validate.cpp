// Checks on initial conditions before step 0. Every failure is one line naming
// the source, the particle (its species unless gas) and the dataset name, so the
// user can find the particle in their file.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <numeric>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "io/initial_conditions.hpp"

namespace sphs {
namespace {

struct Checked {
  Field field;
  const char* dataset;  // name the user sees in the file
};

// Shortest text that reads back as v ("-0.1", not "-0.10000000000000001").
std::string fmt(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

// "name[k]" built by appending: GCC 12 warns falsely (-Wrestrict) on "[" + std::string.
std::string indexed(const char* name, int k) {
  std::string s(name);
  s += '[';
  s += std::to_string(k);
  s += ']';
  return s;
}

const ParticleData& of(const InitialConditions& ic, Species s) {
  return s == Species::gas ? ic.gas : ic.dark_matter;
}
ParticleData& of(InitialConditions& ic, Species s) {
  return s == Species::gas ? ic.gas : ic.dark_matter;
}

// "particle id 12" for gas (the common case keeps its short form), "dark matter
// particle id 12" otherwise.
std::string who(Species s, std::int64_t id) {
  const std::string kind = s == Species::gas ? "" : std::string(species_info(s).name) + " ";
  return kind + "particle id " + std::to_string(id);
}

[[noreturn]] void fail(const InitialConditions& ic, Species s, std::size_t i,
                       const std::string& what) {
  throw InputError(ic.source + ": " + who(s, of(ic, s).id()[i]) + ": " + what);
}

void check_finite(const InitialConditions& ic, Species s) {
  const ParticleData& p = of(ic, s);
  const int dim = ic.box.dimension;
  const Checked fields[] = {{Field::position, "Coordinates"},
                            {Field::velocity, "Velocities"},
                            {Field::mass, "Masses"},
                            {Field::smoothing_length, "SmoothingLength"},
                            {Field::entropy, ic.thermal_dataset()},
                            {Field::density, "Density"}};
  for (const Checked& c : fields) {
    if (!p.has(c.field) || (s != Species::gas && c.field != Field::position &&
                            c.field != Field::velocity && c.field != Field::mass))
      continue;
    const int nc = components_of(c.field) == 3 ? dim : components_of(c.field);
    for (int k = 0; k < nc; ++k) {
      const double* col = p.column(c.field, k);
      for (std::size_t i = 0; i < p.size(); ++i)
        if (!std::isfinite(col[i]))
          fail(ic, s, i,
               (nc > 1 ? indexed(c.dataset, k) : std::string(c.dataset)) + " = " + fmt(col[i]) +
                   " (NaN or Inf)");
    }
  }
}

void check_values(const InitialConditions& ic, Species s) {
  const ParticleData& p = of(ic, s);
  const double* m = p.column(Field::mass);
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.id()[i] < 0) fail(ic, s, i, "ParticleIDs is negative");
    if (!(m[i] > 0)) fail(ic, s, i, "Masses = " + fmt(m[i]) + " (must be > 0)");
    if (s == Species::gas && p.column(Field::entropy)[i] < 0)
      fail(ic, s, i,
           std::string(ic.thermal_dataset()) + " = " + fmt(p.column(Field::entropy)[i]) +
               " (must be >= 0)");
  }
}

void check_duplicate_ids(const InitialConditions& ic) {
  std::vector<std::int64_t> ids(ic.gas.id(), ic.gas.id() + ic.gas.size());
  ids.insert(ids.end(), ic.dark_matter.id(), ic.dark_matter.id() + ic.dark_matter.size());
  std::sort(ids.begin(), ids.end());
  const auto dup = std::adjacent_find(ids.begin(), ids.end());
  if (dup != ids.end())
    throw InputError(ic.source + ": particle id " + std::to_string(*dup) +
                     ": ParticleIDs duplicated (ids must be unique)");
}

// Periodic: wrap into [0, L). Closed: any coordinate outside [0, L) is an error.
void check_box(InitialConditions& ic, Species s) {
  ParticleData& p = of(ic, s);
  for (int d = 0; d < ic.box.dimension; ++d) {
    double* x = p.column(Field::position, d);
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (ic.box.inside(x[i], d)) continue;
      if (ic.box.periodic) {
        x[i] = ic.box.wrap(x[i], d);
      } else {
        fail(ic, s, i,
             indexed("Coordinates", d) + " = " + fmt(x[i]) + " outside the non-periodic box [0, " +
                 fmt(ic.box.size[d]) + ")");
      }
    }
  }
}

// Lexicographic sort of positions; equal neighbours in that order are coincident.
void check_coincident(const InitialConditions& ic) {
  const std::size_t n = ic.gas.size();
  const double* x = ic.gas.column(Field::position, 0);
  const double* y = ic.gas.column(Field::position, 1);
  const double* z = ic.gas.column(Field::position, 2);
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t{0});
  auto key = [&](std::size_t i) { return std::array<double, 3>{x[i], y[i], z[i]}; };
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return key(a) < key(b); });
  for (std::size_t k = 1; k < n; ++k)
    if (key(order[k]) == key(order[k - 1]))
      fail(ic, Species::gas, order[k],
           "Coordinates coincide with particle id " + std::to_string(ic.gas.id()[order[k - 1]]) +
               " (SPH needs distinct positions)");
}

}  // namespace

void validate_initial_conditions(InitialConditions& ic, double target_neighbours) {
  for (Species s : {Species::gas, Species::dark_matter}) {
    if (of(ic, s).size() == 0) continue;
    check_finite(ic, s);
    check_values(ic, s);
  }
  check_duplicate_ids(ic);
  for (Species s : {Species::gas, Species::dark_matter})
    if (of(ic, s).size() > 0) check_box(ic, s);
  if (ic.gas.size() == 0) return;
  check_coincident(ic);
  guess_smoothing_lengths(ic.gas, ic.box, target_neighbours);
}

}  // namespace sphs
