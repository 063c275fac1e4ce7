// The integer time line of a run and its mapping to physical time.
//
// Integer time ti runs over [0, end()]; a particle on time bin b takes steps of
// step_of_bin(b) = 2^(max_bin - b) integer units, dt = dt_max / 2^b (SWIFT's and
// GADGET's power-of-two bins: Schaller et al. 2024, sect. 2.4; docs/physics.md 7.3);
// dt_max is the longest step, by default the run length over a power of two (SWIFT's).
// This object is the only place where an integer interval becomes a time: the
// drift, kick and thermal-kick factors of any interval come from here, so that a
// comoving run (ti mapped to ln a, factors integrated over H(a)) changes this file
// and nothing that calls it.
//
// Two mappings: linear, t = time_begin + ti dt_base; and comoving (a Cosmology
// section, docs/cosmology.md "Time line"), ln a = ln a_begin + ti dlna_base, where
// dt_max is a step in ln a, time is cosmic time t(a), and the factors are the
// integrals of the cosmology over the interval in ln a: drift dt/a^2, kicks dt/a
// (the velocity v' = a^2 dx/dt under gravity).
#pragma once

#include <bit>
#include <cstdint>
#include <memory>

#include "cosmology/cosmology.hpp"
#include "particles/particle_data.hpp"
#include "timestep/kick_drift.hpp"

namespace sphs {

class StateReader;
class StateWriter;

class TimeLine {
 public:
  TimeLine() = default;
  // dt_max > 0, 1 <= max_bin <= 56; InputError naming TimeIntegration:dt_max or
  // time_end otherwise.
  TimeLine(double time_begin, double time_end, double dt_max, int max_bin);
  // Comoving: from a_begin to a_end of the cosmology, dlna_max the longest step
  // in ln a (TimeIntegration:dt_max); InputError naming it otherwise.
  TimeLine(std::shared_ptr<const cosmology::Cosmology> cosmology, double dlna_max, int max_bin);

  bool comoving() const { return cosmology_ != nullptr; }
  const cosmology::Cosmology* cosmology() const { return cosmology_.get(); }
  // The scale factor at ti (1 without a cosmology).
  double scale_factor(integertime_t ti) const;
  // A time step dt (time) at ti on the time line's own axis: dt, or H(a) dt in ln a.
  double on_axis(double dt, integertime_t ti) const;
  // The time step that bin_for_step at ti0 maps to [ti0, ti1] (or a step shorter
  // by rounding, never a longer one): a cap that ends a step by ti1.
  double step_as_time(integertime_t ti0, integertime_t ti1) const {
    const double axis = double(ti1 - ti0) * dt_base_;
    return comoving() ? axis / on_axis(1.0, ti0) : axis;
  }

  int max_bin() const { return max_bin_; }
  integertime_t end() const { return end_; }  // ti of time_end
  integertime_t step_of_bin(int bin) const { return integertime_t{1} << (max_bin_ - bin); }

  double time_of(integertime_t ti) const;
  // Nearest integer time of t (output times, restarts).
  integertime_t ti_of(double t) const;

  // Time between ti0 and ti1 (the step report).
  double duration(integertime_t ti0, integertime_t ti1) const {
    return comoving() ? time_of(ti1) - time_of(ti0) : (ti1 - ti0) * dt_base_;
  }
  // x += v * drift_factor over [ti0, ti1].
  double drift_factor(integertime_t ti0, integertime_t ti1) const {
    return comoving() ? integral(cosmology::Integral::drift, ti0, ti1) : (ti1 - ti0) * dt_base_;
  }
  // v += a * factor over [ti0, ti1] (a whole interval: output velocities).
  double kick_factor(integertime_t ti0, integertime_t ti1) const {
    return comoving() ? integral(cosmology::Integral::gravity_kick, ti0, ti1)
                      : (ti1 - ti0) * dt_base_;
  }
  // v += a * factor for the opening and closing halves of the step [ti0, ti1]
  // (kick1 and kick2 of KDK, split at the integer midpoint); also the weights of
  // the conservative pairs, which are halves of signed integer intervals around
  // the current time.
  double kick_first_half(integertime_t ti0, integertime_t ti1) const {
    return comoving() ? kick_factor(ti0, midpoint(ti0, ti1)) : 0.5 * double(ti1 - ti0) * dt_base_;
  }
  double kick_second_half(integertime_t ti0, integertime_t ti1) const {
    return comoving() ? kick_factor(midpoint(ti0, ti1), ti1) : 0.5 * double(ti1 - ti0) * dt_base_;
  }
  // The gas's kicks and predictions: the hydrodynamic rates with the hydro kick
  // (comoving, gamma = 5/3: integral dt/a^2, the drift's, for v' and A alike), the
  // other accelerations with the gravity kick above (docs/cosmology.md "Comoving
  // hydrodynamics"). One length each outside a comoving run.
  KickFactors opening_kick(integertime_t ti0, integertime_t ti1) const {
    const double gravity = kick_first_half(ti0, ti1);
    if (!comoving()) return KickFactors::same(gravity);
    return {hydro_kick(ti0, midpoint(ti0, ti1)), gravity};
  }
  KickFactors closing_kick(integertime_t ti0, integertime_t ti1) const {
    const double gravity = kick_second_half(ti0, ti1);
    if (!comoving()) return KickFactors::same(gravity);
    return {hydro_kick(midpoint(ti0, ti1), ti1), gravity};
  }
  KickFactors prediction(integertime_t ti0, integertime_t ti1) const {
    if (!comoving()) return KickFactors::same(drift_factor(ti0, ti1));
    return {hydro_kick(ti0, ti1), kick_factor(ti0, ti1)};
  }
  KickFactors opening_kick_excess_factors(integertime_t ti_begin, integertime_t end_old,
                                          integertime_t end_new) const {
    const double gravity = opening_kick_excess(ti_begin, end_old, end_new);
    if (!comoving()) return KickFactors::same(gravity);
    return {hydro_kick(ti_begin, midpoint(ti_begin, end_old)) -
                hydro_kick(ti_begin, midpoint(ti_begin, end_new)),
            gravity};
  }
  // Comoving gas: a hydrodynamic time step (Courant, acceleration) in the primed
  // variables is a step of integral dt/a^2; times this factor (a^2 at ti, else 1) it
  // is a time.
  double hydro_time_scale(integertime_t ti) const {
    if (!comoving()) return 1.0;
    const double a = scale_factor(ti);
    return a * a;
  }
  // a^2 H(a) at ti: the Hubble flow in the primed velocities (0 outside a comoving run).
  double hubble_flow(integertime_t ti) const {
    if (!comoving()) return 0.0;
    const double a = scale_factor(ti);
    return a * a * cosmology_->hubble(a);
  }
  // What an opening kick over the step [ti_begin, end_old] gave beyond one over
  // [ti_begin, end_new]: the part the limiter's wake-up takes back.
  double opening_kick_excess(integertime_t ti_begin, integertime_t end_old,
                             integertime_t end_new) const {
    if (comoving()) return kick_first_half(ti_begin, end_old) - kick_first_half(ti_begin, end_new);
    return 0.5 * double(end_old - end_new) * dt_base_;
  }

  // The steps the run's last, partial dt_max takes: every particle ends at end(), so what
  // remains after the last whole dt_max is covered by its binary digits, one step of every
  // particle each (0 when the run is a whole number of dt_max, as it always is for steps of
  // the run length over a power of two).
  int remainder_steps() const {
    return std::popcount(static_cast<std::uint64_t>(end_ % step_of_bin(0)));
  }

  // The bin of a new step of at most dt (time) starting at ti: the longest step that fits
  // dt, made shorter until it starts at one of its own synchronisation points and
  // ends by end(). max_bin() if none fits.
  int bin_for_step(double dt, integertime_t ti) const;

  // Checkpoints: the mapping is stored and must match bitwise on restart (the same
  // integer times must mean the same physical times). check_mapping fails naming
  // TimeIntegration:time_begin / dt_max.
  void save_mapping(StateWriter& out) const;
  void check_mapping(StateReader& in) const;

 private:
  // The integer midpoint at which KDK splits a step's kicks.
  static integertime_t midpoint(integertime_t ti0, integertime_t ti1) {
    return ti0 + (ti1 - ti0) / 2;
  }
  double hydro_kick(integertime_t ti0, integertime_t ti1) const {
    return integral(cosmology::Integral::hydro_kick, ti0, ti1);
  }
  double integral(cosmology::Integral q, integertime_t ti0, integertime_t ti1) const {
    return cosmology_->factor(q, log_a_begin_ + ti0 * dt_base_, log_a_begin_ + ti1 * dt_base_);
  }

  std::shared_ptr<const cosmology::Cosmology> cosmology_;
  double time_begin_ = 0.0;
  double log_a_begin_ = 0.0;
  double dt_base_ = 1.0;  // time (comoving: ln a) of one integer unit: dt_max / 2^max_bin
  int max_bin_ = 40;
  integertime_t end_ = 0;
};

}  // namespace sphs
