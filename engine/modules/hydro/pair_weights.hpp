// The integer weights of TimeIntegration:conservative_pairs (conservative_pairs.hpp
// derives them): the steps of a pair's particles on both sides of the current time,
// and the corrections of a limiter wake-up. All lengths are integer times, twice
// the weight in units of half an integer step.
#pragma once

#include <algorithm>
#include <cstddef>

#include "driver/pass.hpp"
#include "timeline/time_line.hpp"

namespace sphs {

// 2 c_xy for an active y: the pair weight W_xy less what x's own kicks give it,
// split into the parts before (closing) and after (opening) the current time.
struct PairWeight {
  integertime_t closing, opening;
  bool operator==(const PairWeight&) const = default;
};

class PairWeights {
 public:
  PairWeights(const ParticleData& gas, const PassState& pass, const TimeLine& time_line,
              bool limiter, bool wake_pass)
      : ti_begin_(gas.ti_begin()),
        ti_end_(gas.ti_end()),
        bin_(gas.bytes(limiter ? Field::limited_time_bin : Field::new_time_bin)),
        wake_excess_(gas.has(Field::wake_excess) ? gas.ints(Field::wake_excess) : nullptr),
        time_line_(time_line),
        now_(pass.now),
        all_active_(pass.all_active),
        final_step_(pass.kind == PassKind::final_step),
        wake_pass_(wake_pass) {}

  bool is_active(std::size_t i) const { return all_active_ || ti_end_[i] == now_; }
  // Steps in integer time of an active particle on both sides of the current time.
  integertime_t step_closed(std::size_t i) const { return now_ - ti_begin_[i]; }
  integertime_t step_opened(std::size_t i) const {
    return final_step_ ? 0 : time_line_.step_of_bin(bin_[i]);
  }
  PairWeight reaction_weight(std::size_t x, std::size_t y) const {
    if (!is_active(x)) return {step_closed(y), step_opened(y)};
    return {std::min(step_closed(x), step_closed(y)) - step_closed(x),
            std::min(step_opened(x), step_opened(y)) - step_opened(x)};
  }

  // Wake-ups (conservative_pairs.hpp, "A limiter wake-up"; decision 11.18, own
  // derivation). x closes now a step that the limiter shortened by wake_excess[x]
  // after its opening kick at t0 = ti_begin[x].
  bool closes_woken_step(std::size_t x) const { return wake_excess_[x] > 0 && ti_end_[x] == now_; }
  // ... in a pass that applies the corrections.
  bool wake_pending(std::size_t x) const { return wake_pass_ && closes_woken_step(x); }
  // 2 x (the opening weight that the pair x-z got at t0) - 2 x (what it should have got
  // with the shortened steps): min(o_x, o_z) - min(n_x, n_z), o the opening step at t0 as
  // kicked, n as it became. z sleeping through t0 (began before): the pair was on x's
  // time line, o_z = n_z = infinity. z began after t0: its step at t0 (if any) ended by
  // now, within x's shortened step: no change.
  integertime_t wake_part(std::size_t x, std::size_t z) const {
    const integertime_t t0 = ti_begin_[x];
    const integertime_t nx = now_ - t0, ox = nx + wake_excess_[x];
    const integertime_t bz = ti_begin_[z];
    if (bz < t0) return ox - nx;
    if (bz > t0) return 0;
    const integertime_t nz = ti_end_[z] - bz, oz = nz + wake_excess_[z];
    return std::min(ox, oz) - std::min(nx, nz);
  }
  // The pair's correction now, the same seen from x and from z (hence antisymmetric
  // impulses): the parts of the particles that close a woken step now, once if both
  // opened at the same time (then wake_part(x, z) = wake_part(z, x) is the pair's).
  integertime_t wake_correction(std::size_t x, std::size_t z) const {
    const bool px = wake_pending(x), pz = wake_pending(z);
    if (px && pz && ti_begin_[x] == ti_begin_[z]) return wake_part(x, z);
    return (px ? wake_part(x, z) : 0) + (pz ? wake_part(z, x) : 0);
  }

 private:
  const integertime_t* ti_begin_;
  const integertime_t* ti_end_;
  const time_bin_t* bin_;  // the new steps' bins (after the limiter)
  const integertime_t* wake_excess_;
  const TimeLine& time_line_;
  integertime_t now_;
  bool all_active_, final_step_, wake_pass_;
};

}  // namespace sphs
