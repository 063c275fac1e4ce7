#include "timeline/time_line.hpp"

#include <cmath>

#include "core/error.hpp"
#include "core/state_archive.hpp"

namespace sphs {

TimeLine::TimeLine(double time_begin, double time_end, double dt_max, int max_bin)
    : time_begin_(time_begin), max_bin_(max_bin) {
  if (!(dt_max > 0.0) || max_bin < 1 || max_bin > 56)
    throw InputError("TimeIntegration:dt_max must be > 0");
  dt_base_ = dt_max / std::ldexp(1.0, max_bin);
  const double span = (time_end - time_begin) / dt_base_;
  if (!(span >= 0.0) || span > 4.0e18)
    throw InputError("TimeIntegration:time_end: the run spans too many dt_max (at most 2^22)");
  end_ = static_cast<integertime_t>(std::llround(span));
}

integertime_t TimeLine::ti_of(double t) const {
  return static_cast<integertime_t>(std::llround((t - time_begin_) / dt_base_));
}

int TimeLine::bin_for_step(double dt, integertime_t ti) const {
  int bin = 0;
  const double wanted = dt / dt_base_;
  while (bin<max_bin_&& double(step_of_bin(bin))> wanted) ++bin;
  // Longer steps only at their own synchronisation points; never past the end.
  while (bin < max_bin_ && (ti % step_of_bin(bin) != 0 || ti + step_of_bin(bin) > end_)) ++bin;
  return bin;
}

void TimeLine::save_mapping(StateWriter& out) const {
  out.value(time_begin_);
  out.value(dt_base_);
}

void TimeLine::check_mapping(StateReader& in) const {
  // Bitwise equal: the integer time line maps to the same physical times.
  if (in.value<double>() != time_begin_ || in.value<double>() != dt_base_)
    in.fail("the checkpoint's time line differs (TimeIntegration:time_begin or dt_max)");
}

}  // namespace sphs
