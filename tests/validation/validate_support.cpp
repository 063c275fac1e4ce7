// Shared state and snapshot look-up of sphs_validate (validate.hpp).
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "validate.hpp"

namespace sv = sphs::validation;

namespace sphs::validation {

bool failed = false;
std::map<std::string, double> metrics;

void report(const std::string& name, double value, double limit) {
  metrics[name] = value;
  const bool bad = !std::isnan(limit) && !(value <= limit);
  std::printf("%s: %.6g%s\n", name.c_str(), value, bad ? "  (over the threshold: FAIL)" : "");
  if (bad) failed = true;
}

double limit(const Options& o, const std::string& key, double fallback) {
  const auto it = o.limits.find(key);
  return it == o.limits.end() ? fallback : it->second;
}

std::vector<std::filesystem::path> snapshots(const std::string& target) {
  if (std::filesystem::is_directory(target)) {
    auto all = sv::list_snapshots(target);
    if (all.empty()) throw std::runtime_error(target + ": no *_NNNN.hdf5 snapshot");
    return all;
  }
  return {target};
}

sv::Snapshot last(const std::string& target) {
  return sv::read_snapshot(snapshots(target).back());
}

// Distance from `centre` and the radial velocity component.
void radial(const sv::Snapshot& s, double centre, std::vector<double>& r, std::vector<double>& vr) {
  const auto& x = s.field("Coordinates");
  const auto& v = s.field("Velocities");
  r.assign(s.count, 0.0);
  vr.assign(s.count, 0.0);
  for (std::size_t i = 0; i < s.count; ++i) {
    double r2 = 0.0, xv = 0.0;
    for (int d = 0; d < s.dimension; ++d) {
      const double dx = x[3 * i + d] - centre;
      r2 += dx * dx;
      xv += dx * v[3 * i + d];
    }
    r[i] = std::sqrt(r2);
    vr[i] = r[i] > 0.0 ? xv / r[i] : 0.0;
  }
}

}  // namespace sphs::validation
