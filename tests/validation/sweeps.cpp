// sphs_validate checks over several runs: the convergence order of a metric over
// a resolution sweep (optionally below a baseline sweep), and the ratio of a
// metric between a run and its documented bad variant.
#include <cstdio>
#include <cstdlib>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/error_norms.hpp"
#include "validate.hpp"

namespace so = sphs::solutions;

namespace sphs::validation {

// Runs PROBLEM on each N:DIR and fits the convergence order of METRIC.
int check_convergence(int argc, char** argv) {
  if (argc < 7) return 2;
  Options o;
  o.problem = argv[2];
  const std::string metric = argv[3];
  const double min_order = std::atof(argv[4]);
  std::vector<double> resolution, error;
  std::map<double, double> baseline;  // N -> METRIC of the --below run
  bool below = false;
  for (int i = 5; i < argc; ++i) {
    const std::string item = argv[i];
    if (item == "--below") {
      below = true;
      continue;
    }
    const auto colon = item.find(':');
    if (colon == std::string::npos) return 2;
    const std::string n = item.substr(0, colon);
    o.target = item.substr(colon + 1);
    metrics.clear();
    std::printf("--- %s %s: %s\n", below ? "baseline at resolution" : "resolution", n.c_str(),
                o.target.c_str());
    run_check(o);
    if (!metrics.count(metric)) throw std::runtime_error("metric " + metric + " not measured");
    if (below) {
      baseline[std::atof(n.c_str())] = metrics[metric];
    } else {
      resolution.push_back(std::atof(n.c_str()));
      error.push_back(metrics[metric]);
    }
  }
  failed = false;  // per-resolution thresholds do not apply here
  if (resolution.size() < 2) return 2;
  const double order = -so::log_log_slope(resolution, error);
  std::printf("convergence_order_%s: %.4g%s\n", metric.c_str(), order,
              order >= min_order ? "" : "  (below the required order: FAIL)");
  bool ok = order >= min_order;
  // --below: the same METRIC of the baseline at every resolution of the sweep.
  for (std::size_t k = 0; below && k < resolution.size(); ++k) {
    const auto it = baseline.find(resolution[k]);
    if (it == baseline.end()) {
      char text[64];
      std::snprintf(text, sizeof text, "no baseline run at %g", resolution[k]);
      throw std::runtime_error(text);
    }
    const bool lower = error[k] < it->second;
    std::printf("%s_at_%g: %.6g  baseline: %.6g  ratio: %.4g%s\n", metric.c_str(), resolution[k],
                error[k], it->second, error[k] / it->second,
                lower ? "" : "  (not below the baseline: FAIL)");
    ok = ok && lower;
  }
  return ok ? 0 : 1;
}

// Runs PROBLEM on two runs A:DIR and B:DIR and requires METRIC(B) >= FACTOR *
// METRIC(A): B is the documented bad variant (e.g. no time-step limiter) and
// the check asserts that it is measurably worse, not that it passes.
int check_compare(int argc, char** argv) {
  if (argc != 7) return 2;
  Options o;
  o.problem = argv[2];
  const std::string metric = argv[3];
  const double factor = std::atof(argv[4]);
  double value[2] = {NAN, NAN};
  std::string label[2];
  for (int k = 0; k < 2; ++k) {
    const std::string item = argv[5 + k];
    const auto colon = item.find(':');
    if (colon == std::string::npos) return 2;
    label[k] = item.substr(0, colon);
    o.target = item.substr(colon + 1);
    metrics.clear();
    std::printf("--- %s: %s\n", label[k].c_str(), o.target.c_str());
    run_check(o);
    if (!metrics.count(metric)) throw std::runtime_error("metric " + metric + " not measured");
    value[k] = metrics[metric];
  }
  failed = false;  // the per-run thresholds do not apply here
  std::printf("(the per-run FAIL marks above are informational; compare asserts the ratio)\n");
  const double ratio = value[1] / value[0];
  const bool ok = value[1] >= factor * value[0];
  std::printf("%s_ratio_%s_over_%s: %.4g%s\n", metric.c_str(), label[1].c_str(), label[0].c_str(),
              ratio, ok ? "" : "  (below the required factor: FAIL)");
  return ok ? 0 : 1;
}

}  // namespace sphs::validation
