// The bookkeeping of the H iteration (smoothing_length.hpp) that the reference
// loops share (brute_force.hpp, cell_grid.hpp): which particles still iterate,
// their solver states, and the bound H < L of a periodic box. It knows no
// scheme type, so a test that runs many schemes compiles it once.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include "particles/box.hpp"
#include "particles/particle_data.hpp"
#include "smoothing_length/smoothing_length.hpp"
#include "support/errors.hpp"

namespace sphs::reference_detail {

class HIterationSet {
 public:
  // self_term: the kernel's self contribution to the neighbour number
  // (self_neighbours), below which no H reaches the target.
  HIterationSet(ParticleData& p, const Box& box, const SmoothingLengthSettings& settings,
                double self_term, std::string_view kernel)
      : p_(p), settings_(settings), dimension_(box.dimension) {
    if (!(settings.neighbours > self_term))
      throw RunError("brute force density loop: the target neighbour number " +
                     std::to_string(settings.neighbours) + " does not exceed the self term " +
                     std::to_string(self_term) + " of kernel " + std::string(kernel) + " in " +
                     std::to_string(box.dimension) + "D; no smoothing length can reach it");
    // The iteration may not step to H >= L (the image sum would miss images):
    // bound it just below the smallest periodic length. A particle that still
    // wants a larger H cannot reach its neighbour number in this box: RunError.
    if (box.periodic)
      for (int d = 0; d < box.dimension; ++d) L_min_ = std::min(L_min_, box.size[d]);
    box_limits_h_ = L_min_ <= settings_.h_max;
    if (box_limits_h_) settings_.h_max = std::nextafter(L_min_, 0.0);
    state_.resize(p.size());
    pending_.assign(p.size(), 0);
  }

  // Particle i takes part (its H moved onto the bound if above it).
  void add(std::size_t i) {
    if (pending_[i]) return;
    pending_[i] = 1;
    ++n_pending_;
    double& H = p_.at(Field::smoothing_length, i);
    if (H > settings_.h_max) H = settings_.h_max;
  }
  bool pending(std::size_t i) const { return pending_[i] != 0; }
  bool done() const { return n_pending_ == 0; }
  int at_limit() const { return at_limit_; }

  // After a density evaluation of the pending particles: one solver step for
  // each. Returns those that converged (no longer pending), in index order, to
  // be finished. RunError for a particle that failed or needs H >= L.
  const std::vector<std::size_t>& step() {
    converged_.clear();
    for (std::size_t i = 0; i < pending_.size(); ++i) {
      if (!pending_[i]) continue;
      const HStatus status = update_smoothing_length(state_[i], p_, i, settings_);
      if (status == HStatus::failed)
        throw RunError(smoothing_length_failure_report(state_[i], p_, i, settings_, dimension_));
      if (status != HStatus::converged) continue;
      if (state_[i].at_limit && box_limits_h_ &&
          p_.at(Field::smoothing_length, i) == settings_.h_max)
        throw RunError("brute force density loop: particle id " + std::to_string(p_.id()[i]) +
                       " needs a smoothing length H >= box size " + std::to_string(L_min_) +
                       " to reach " + std::to_string(settings_.neighbours) + " neighbours (has " +
                       std::to_string(p_.at(Field::weighted_neighbours, i)) +
                       "); the periodic reference needs H < L (use more particles or fewer "
                       "neighbours)");
      pending_[i] = 0;
      --n_pending_;
      if (state_[i].at_limit) ++at_limit_;
      converged_.push_back(i);
    }
    return converged_;
  }

 private:
  ParticleData& p_;
  SmoothingLengthSettings settings_;  // h_max bounded by the box
  int dimension_;
  double L_min_ = std::numeric_limits<double>::infinity();
  bool box_limits_h_ = false;
  std::vector<SmoothingLengthIteration> state_;
  std::vector<char> pending_;
  std::size_t n_pending_ = 0;
  int at_limit_ = 0;
  std::vector<std::size_t> converged_;
};

}  // namespace sphs::reference_detail
