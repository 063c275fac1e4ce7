// CONSERVATIVE PAIRS (TimeIntegration:conservative_pairs; decision 11.18). The force
// loop is a gather: with individual steps an active i takes f_ij at its own times and
// an inactive neighbour j takes f_ji at other times, so the pair impulses do not
// cancel (momentum drifts ~1e-5, SPHS's dm/dt is not conserved either). With the
// option each pair is integrated on the time line of its particle with the shorter
// step (AREPO's rule for fluxes, Springel 2010 sect. 7, adapted to KDK):
//   - In KDK an active i receives from the force evaluated at t_k the impulse
//     F_ij w_i, w_i = (s_i^- + s_i^+)/2 (kick2 closes the step s^- that ends at t_k,
//     kick1 opens the next one, s^+; s^+ = 0 at the last step, s^- = 0 at the start).
//   - Pair weight W_ij = W_ji: one particle a active, W = w_a; both active,
//     W = [min(s_i^-, s_j^-) + min(s_i^+, s_j^+)]/2, the shorter step on either side of
//     t_k (bins at force time; equal old bins with different new steps included).
//   - Reaction: after the time steps (and the limiter) of a cell and its neighbours,
//     reaction(c <- cj) tasks gather, for every particle x of c (active or not), x's
//     rates from each ACTIVE neighbour y with the weight c_xy = W_xy - [x active] w_x
//     (closing and opening halves apart; pair_weights.hpp), through the scheme's own
//     force interact (x-side, the function of the force loop) and the linear part of
//     its add + finish. kick2 (kick_drift.hpp apply_impulse) applies the closing part
//     of an active particle's sum at once and defers the rest to the particle's next
//     closing kick (why: close_steps in hydro_bodies.hpp). Every pair thus gives both
//     particles +-F_ij W_ij for every evaluation: at a time where every particle has
//     closed its step (the run's end) momentum and mass are conserved to round-off.
//     Multimass, F_ij is the pair's momentum rate m_i a_ij + mdot_ij v_i with the
//     predicted m, v of the force loop, both in the kicks (Field::momentum_rate) and
//     in the impulses (momenta, not velocity changes; force_rates), so that it cancels
//     pair by pair.
//   - The force loop is not filtered: the rates of i sum all its pairs (the reaction
//     corrects the kicks), so the prediction of a particle (drift: v + a dt) and its
//     positions are those of the plain scheme up to the corrections; the prediction is
//     not conservative (outputs are drifted predictions, so statistics.txt still shows
//     the prediction's momentum error between synchronisation points).
//   - The reaction needs the state the force loop saw, so in this mode kick2 follows
//     the reaction: end_force -> timestep -> [limiter] -> reaction -> kick2 -> kick1
//     (kick2 and timestep only read and write i's own fields; SPHS's mass time step
//     reads the predicted instead of the closed mass).
//   - A limiter wake-up of x (shorten_step) takes back the unused part of x's opening
//     kick at t0 after x's partners z received their shares of x's pairs, whose weights
//     the shorter step has changed: the pair's opening weight at t0 should have been
//     min(n_x, n_z)/2 with the shortened steps n, not min(o_x, o_z)/2 with the kicked o
//     (wake_part). There is no record of the pairs' forces at t0, so: the undo (x's own
//     rates at t0: right for x's trajectory while it waits) is given back at the close of
//     the shortened step through Field::deferred_impulse, and there the pair correction
//     is taken from both particles with the forces of that time, c_xz -= (min(o) -
//     min(n)) in the reaction loop (wake_correction; x also gathers from sleeping
//     neighbours then) and x's rate from no pair over the excess in kick2
//     (wake_own_correction). The impulses stay antisymmetric (momentum and mass to
//     round-off); the woken particle and its partners differ from an exact per-pair
//     undo by (dF/dt)(t - t0) x excess, the order of the deferred corrections above.
#pragma once

#include <cstddef>
#include <string_view>
#include <utility>

#include "hydro/loops.hpp"
#include "modules/hydro/pair_weights.hpp"
#include "timeline/time_line.hpp"
#include "timestep/kick_drift.hpp"

namespace sphs {

// The reaction loop: x gathers its rates from the active neighbours y within
// max(H_x, H_y), weighted pair by pair.
struct ReactionLoop {
  static constexpr std::string_view name = "reaction";
  static constexpr bool reach_of_both = true;
};

// The impulse field holds, per particle, the closing then the opening half.
inline constexpr std::size_t impulse_width = 2 * impulse_components;

template <class Scheme>
class ConservativePairs {
 public:
  ConservativePairs(const Scheme& scheme, ParticleData& gas, const PairWeights& weights,
                    const TimeLine& time_line, integertime_t now)
      : scheme_(scheme), gas_(gas), weights_(weights), time_line_(time_line), now_(now) {}

  // x's rates from its active neighbours y, one scheme force sum per distinct weight
  // (few: one per pair of bins), converted to rates and weighted once per class.
  using ForceSums = decltype(std::declval<const Scheme&>().zero_sums(ForceLoop{}));
  using View = typename Scheme::View;
  static constexpr int classes = 8;
  struct Sums {
    ForceSums s[classes];
    PairWeight weight[classes];
    int n = 0;
  };
  View view(ParticleData& p) const { return scheme_.view(p); }
  Sums zero_sums(ReactionLoop) const { return {}; }
  void interact(ReactionLoop, View& v, std::size_t x, std::size_t y, const PairGeometry& g,
                Sums& s) const {
    PairWeight c{0, 0};
    if (weights_.is_active(y)) {
      c = weights_.reaction_weight(x, y);
      c.closing -= weights_.wake_correction(x, y);
    } else if (weights_.wake_pending(x)) {
      c.closing = -weights_.wake_part(x, y);
    }
    if (c.closing == 0 && c.opening == 0) return;
    int k = 0;
    while (k < s.n && s.weight[k] != c) ++k;
    if (k == classes) {  // more distinct weights than slots: bank them, start again
      add_reaction(gas_, v, x, s);
      s = Sums{};
      k = 0;
    }
    if (k == s.n) {
      s.weight[k] = c;
      ++s.n;
    }
    scheme_.interact(ForceLoop{}, v, x, y, g, s.s[k]);
  }
  void add(ReactionLoop, View& v, std::size_t x, const Sums& s) const {
    add_reaction(gas_, v, x, s);
  }

  // The part of a woken particle's rates that comes from no pair (add_reaction: the
  // scheme's finish terms), taken back over the excess as its undo took it (the undo
  // itself is given back through Field::deferred_impulse, shorten_step); at force
  // time, before the kicks.
  void wake_own_correction(ParticleData& p, std::size_t begin, std::size_t end) const {
    View v = scheme_.view(p);
    const integertime_t* excess = p.ints(Field::wake_excess);
    double* J = p.block(Field::reaction_impulse);
    for (std::size_t x = begin; x < end; ++x) {
      if (!weights_.wake_pending(x)) continue;
      double base[impulse_components];
      force_rates(p, v, x, scheme_.zero_sums(ForceLoop{}), base);
      const double w = time_line_.opening_kick_excess(now_, now_ + excess[x], now_);
      for (std::size_t q = 0; q < impulse_components; ++q) J[impulse_width * x + q] -= w * base[q];
    }
  }

 private:
  // The rates (dv/dt, dA/dt, dm/dt) the scheme's add + finish make of one force sum
  // for x, through x's own rate fields (saved and restored: no other task reads them
  // while the reaction tasks of x's cell run, see the graph). Multimass, the first three
  // are d(m v)/dt = m dv/dt + dm/dt v of x's predicted m, v (Field::momentum_rate, what
  // the kicks integrate: kick_drift.hpp), so that the pairs' momentum terms cancel.
  void force_rates(ParticleData& p, View& v, std::size_t x, const ForceSums& sums,
                   double (&out)[impulse_components]) const {
    // mass_rate, mass_full and momentum_rate come together (SPHS mass dissipation).
    const bool multimass = p.has(Field::mass_full);
    double saved[9];
    for (int d = 0; d < 3; ++d) saved[d] = p.at(Field::acceleration, x, d);
    saved[3] = p.at(Field::entropy_rate, x);
    saved[4] = multimass ? p.at(Field::mass_rate, x) : 0.0;
    saved[5] = p.at(Field::signal_velocity, x);
    for (int d = 0; d < 3; ++d) saved[6 + d] = multimass ? p.at(Field::momentum_rate, x, d) : 0.0;
    scheme_.reset(ForceLoop{}, p, x);
    scheme_.add(ForceLoop{}, v, x, sums);
    scheme_.finish(ForceLoop{}, p, x);
    impulse_rates(p, x, out);
    for (int d = 0; d < 3; ++d) p.at(Field::acceleration, x, d) = saved[d];
    p.at(Field::entropy_rate, x) = saved[3];
    if (multimass) p.at(Field::mass_rate, x) = saved[4];
    p.at(Field::signal_velocity, x) = saved[5];
    if (multimass)
      for (int d = 0; d < 3; ++d) p.at(Field::momentum_rate, x, d) = saved[6 + d];
  }

  // impulse[x] += sum over classes of c (dt/2) x (rates(sums) - rates(0)): the linear
  // part of add + finish (finish may add terms that do not come from the pairs, SPHS's
  // d rho/dt|_m heating). Closing and opening parts apart (close_steps).
  void add_reaction(ParticleData& p, View& v, std::size_t x, const Sums& s) const {
    if (s.n == 0) return;
    double base[impulse_components], rates[impulse_components];
    force_rates(p, v, x, scheme_.zero_sums(ForceLoop{}), base);
    double* J = p.block(Field::reaction_impulse) + impulse_width * x;
    for (int k = 0; k < s.n; ++k) {
      force_rates(p, v, x, s.s[k], rates);
      const double wc = time_line_.kick_second_half(now_ - s.weight[k].closing, now_);
      const double wo = time_line_.kick_first_half(now_, now_ + s.weight[k].opening);
      for (std::size_t q = 0; q < impulse_components; ++q) {
        J[q] += wc * (rates[q] - base[q]);
        J[impulse_components + q] += wo * (rates[q] - base[q]);
      }
    }
  }

  const Scheme& scheme_;
  ParticleData& gas_;
  const PairWeights& weights_;
  const TimeLine& time_line_;
  integertime_t now_;
};

}  // namespace sphs
