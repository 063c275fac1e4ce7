#include "runner/comoving_outputs.hpp"

#include <cmath>

#include "core/error.hpp"

namespace sphs {

void check_output_ratio(const std::string& key, double ratio) {
  if (!(ratio > 1.0))
    throw InputError(key + " = " + std::to_string(ratio) +
                     " must be > 1 in a comoving run (the ratio of successive scale factors)");
}

double comoving_output_after(const cosmology::Cosmology& c, double a_first, double ratio,
                             double t) {
  const double k = std::round(std::log(c.scale_factor_at_time(t) / a_first) / std::log(ratio));
  return c.time_since_big_bang(a_first * std::pow(ratio, k + 1.0));
}

std::vector<double> comoving_snapshot_times(const cosmology::Cosmology& c, double a_first,
                                            double ratio) {
  const double a_begin = c.parameters().a_begin, a_end = c.parameters().a_end;
  if (a_first == 0.0) a_first = a_begin;
  if (!(a_first >= a_begin * (1 - 1e-12) && a_first <= a_end * (1 + 1e-12)))
    throw InputError("Snapshots:scale_factor_first = " + std::to_string(a_first) +
                     " is outside the run's Cosmology:a_begin to a_end");
  check_output_ratio("Snapshots:delta_time", ratio);
  std::vector<double> times;
  for (long k = 0;; ++k) {
    const double a = a_first * std::pow(ratio, double(k));
    if (a >= a_end * (1 - 1e-12)) break;
    times.push_back(c.time_since_big_bang(std::max(a, a_begin)));
  }
  times.push_back(c.time_end());  // always one at a_end
  return times;
}

void to_peculiar_velocities(ParticleData& p, double a) {
  for (int d = 0; d < 3; ++d) {
    double* v = p.column(Field::velocity, d);
    for (std::size_t i = 0; i < p.size(); ++i) v[i] /= a;
  }
}

std::vector<std::pair<std::string, double>> cosmology_attributes(const cosmology::Cosmology& c,
                                                                 double a) {
  const cosmology::CosmologyParameters& p = c.parameters();
  return {{"Scale-factor", a},
          {"Redshift", 1.0 / a - 1.0},
          {"h", p.h},
          {"H0 [internal units]", c.H0()},
          {"H [internal units]", c.hubble(a)},
          {"Omega_cdm", p.Omega_cdm},
          {"Omega_b", p.Omega_b},
          {"Omega_m", p.Omega_cdm + p.Omega_b},
          {"Omega_lambda", p.Omega_lambda},
          {"Omega_r", p.Omega_r},
          {"Omega_k", c.background().Omega_k()},
          {"w_0", p.w_0},
          {"w_a", p.w_a},
          {"a_beg", p.a_begin},
          {"a_end", p.a_end},
          {"Universe age [internal units]", c.time_since_big_bang(a)}};
}

}  // namespace sphs
