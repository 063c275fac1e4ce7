// The limiter's neighbour loop through gather_range: i gathers the largest time
// bin of its neighbours within max(H_i, H_j) (time_integration.hpp).
#include <algorithm>
#include <string_view>

#include "modules/time_integration/time_integration.hpp"
#include "space/interaction_gather.hpp"

namespace sphs {
namespace {

struct LimiterLoop {
  static constexpr std::string_view name = "limiter";
  static constexpr bool reach_of_both = true;
};

struct LimiterOps {
  struct View {
    const time_bin_t* bin;
    const time_bin_t* new_bin;
    const integertime_t* ti_end;
    time_bin_t* nb_all;
    time_bin_t* nb_active;
    integertime_t now;
  };
  struct Sums {
    int all = -1, active = -1;
  };
  integertime_t now;
  View view(ParticleData& p) const {
    return {p.time_bin(),
            p.bytes(Field::new_time_bin),
            p.ti_end(),
            p.bytes(Field::neighbour_time_bin),
            p.bytes(Field::neighbour_active_bin),
            now};
  }
  Sums zero_sums(LimiterLoop) const { return {}; }
  void interact(LimiterLoop, View& v, std::size_t, std::size_t j, const PairGeometry&,
                Sums& s) const {
    if (v.ti_end[j] == v.now) {
      s.all = std::max<int>(s.all, v.new_bin[j]);
      s.active = std::max<int>(s.active, v.new_bin[j]);
    } else {
      s.all = std::max<int>(s.all, v.bin[j]);
    }
  }
  void add(LimiterLoop, View& v, std::size_t i, const Sums& s) const {
    v.nb_all[i] = static_cast<time_bin_t>(std::max<int>(v.nb_all[i], s.all));
    v.nb_active[i] = static_cast<time_bin_t>(std::max<int>(v.nb_active[i], s.active));
  }
};

template <int Dim>
void gather(const Space& space, ParticleData& gas, const Interaction& in, integertime_t now) {
  gather_interaction<Dim>(space, LimiterOps{now}, LimiterLoop{}, gas, in,
                          [](std::size_t) { return true; });
}

}  // namespace

void gather_limiter_bins(int dimension, const Space& space, ParticleData& gas,
                         const Interaction& in, integertime_t now) {
  if (dimension == 1)
    gather<1>(space, gas, in, now);
  else if (dimension == 2)
    gather<2>(space, gas, in, now);
  else
    gather<3>(space, gas, in, now);
}

}  // namespace sphs
