// The part of the small-box harness (small_box.hpp) that knows no scheme:
// the box, the particles, the target densities, the H settings and the read
// back. SmallBox<Scheme, Evaluator> derives from it, so a test that builds
// boxes for many schemes and kernels compiles this once, not once per scheme.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "harness/particle_sets.hpp"
#include "kernels/kernel.hpp"
#include "particles/box.hpp"
#include "particles/particle_data.hpp"
#include "reference/brute_force.hpp"
#include "smoothing_length/smoothing_length.hpp"

namespace sphs {

class SmallBoxState {
 public:
  SmoothingLengthSettings& smoothing_length_settings() { return settings_; }
  std::size_t size() const { return p_.size(); }
  ParticleData& particles() { return p_; }
  const ParticleData& particles() const { return p_; }
  const Box& box() const { return box_; }
  const BruteForceCounts& counts() const { return last_; }
  double value(Field f, std::size_t i, int component = 0) const { return p_.at(f, i, component); }
  std::vector<double> field(Field f, int component = 0) const {
    const double* c = p_.column(f, component);
    return std::vector<double>(c, c + p_.size());
  }
  Vec3 position(std::size_t i) const {
    return {p_.at(Field::position, i, 0), p_.at(Field::position, i, 1),
            p_.at(Field::position, i, 2)};
  }
  // Sum over particles of m_i * field_i (component c), e.g. total momentum change.
  double mass_weighted_sum(Field f, int component = 0) const {
    double s = 0.0;
    for (std::size_t i = 0; i < p_.size(); ++i) s += p_.at(Field::mass, i) * p_.at(f, i, component);
    return s;
  }

 protected:
  // dimension: the scheme's; neighbours: the default target N_H.
  SmallBoxState(const Box& box, int dimension, double neighbours) : box_(box) {
    if (box_.dimension != dimension)
      throw std::invalid_argument("SmallBox: box dimension " + std::to_string(box_.dimension) +
                                  " differs from the scheme dimension " +
                                  std::to_string(dimension));
    settings_.neighbours = neighbours;
    settings_.tolerance = 1e-6;
    settings_.max_iterations = 50;
  }

  // Positions placed in the box, equal masses with total mass = volume (rho = 1),
  // ids 1..N, every field of `fields`.
  void take_positions(const std::vector<Vec3>& x, const FieldSet& fields) {
    p_ = ParticleData(x.size(), fields);
    target_density_.assign(x.size(), 1.0);
    const double m = box_.volume() / static_cast<double>(x.size());
    for (std::size_t i = 0; i < x.size(); ++i) {
      for (int d = 0; d < box_.dimension; ++d)
        p_.at(Field::position, i, d) = particle_sets::place(box_, x[i][d], d);
      p_.at(Field::mass, i) = m;
      p_.at(Field::density, i) = 1.0;
      p_.id()[i] = static_cast<std::int64_t>(i + 1);
    }
    h_given_ = false;
  }
  void take_masses(const std::vector<double>& masses) {
    if (masses.empty()) return;
    if (masses.size() != p_.size())
      throw std::invalid_argument("SmallBox::from_arrays: masses and positions differ in size");
    for (std::size_t i = 0; i < masses.size(); ++i) p_.at(Field::mass, i) = masses[i];
  }
  // See SmallBox::from_particles.
  void take_particles(const ParticleData& particles, const FieldSet& needed) {
    for (std::size_t f = 0; f < field_count; ++f)
      if (needed.contains(static_cast<Field>(f)) && !particles.has(static_cast<Field>(f)))
        throw std::invalid_argument("SmallBox::from_particles: the particles lack field " +
                                    std::string(name_of(static_cast<Field>(f))));
    p_ = particles;
    target_density_.resize(p_.size());
    for (std::size_t i = 0; i < p_.size(); ++i) {
      const double rho = p_.at(Field::density, i);
      target_density_[i] = rho > 0.0 ? rho : 1.0;
    }
    h_given_ = p_.size() > 0;
    for (std::size_t i = 0; i < p_.size(); ++i)
      h_given_ = h_given_ && p_.at(Field::smoothing_length, i) > 0.0;
  }

  void set_entropy_value(std::size_t i, double A) {
    p_.at(Field::entropy, i) = A;
    p_.at(Field::entropy_full, i) = A;
  }
  void set_velocity_value(std::size_t i, const Vec3& v) {
    for (int d = 0; d < 3; ++d) {
      const double c = d < box_.dimension ? v[d] : 0.0;
      p_.at(Field::velocity, i, d) = c;
      p_.at(Field::velocity_full, i, d) = c;
    }
  }

  // Before a density loop: H from the mean number density unless given (or
  // kept from the last loop).
  void prepare_density() {
    if (!h_given_) {
      const double n = static_cast<double>(p_.size()) / box_.volume();
      const double H = box_.dimension == 1   ? smoothing_length_guess<1>(settings_.neighbours, n)
                       : box_.dimension == 2 ? smoothing_length_guess<2>(settings_.neighbours, n)
                                             : smoothing_length_guess<3>(settings_.neighbours, n);
      for (std::size_t i = 0; i < p_.size(); ++i) p_.at(Field::smoothing_length, i) = H;
    }
    h_given_ = true;  // later calls start from the converged H
  }
  // Accept the current H after one density evaluation: the convergence test of
  // update_smoothing_length with an infinite tolerance, no bounds.
  SmoothingLengthSettings fixed_h_settings() const {
    SmoothingLengthSettings fixed = settings_;
    fixed.tolerance = std::numeric_limits<double>::infinity();
    fixed.h_min = 0.0;
    fixed.h_max = std::numeric_limits<double>::infinity();
    fixed.max_iterations = 1;
    return fixed;
  }

  Box box_;
  SmoothingLengthSettings settings_;
  ParticleData p_;
  std::vector<double> target_density_;
  bool h_given_ = false;
  BruteForceCounts last_;
};

}  // namespace sphs
