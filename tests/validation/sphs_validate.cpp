// sphs_validate: compares sphs snapshots with the analytic solutions of
// examples/common (the C++ versions, physics.md sections 8 and 10) and exits 1
// when a measured error exceeds its threshold. The checker of the validation
// runs (ValidationRuns.cmake); also usable by hand:
//
//   sphs_validate sod    SNAPSHOT|DIR [--max-l1-density 0.01]
//   sphs_validate sedov  SNAPSHOT|DIR [--max-radius-error 0.03] [--max-energy-error 0.01]
//                        [--max-l1-density-profile X]
//   sphs_validate noh    SNAPSHOT|DIR [--max-density-error 0.15]
//   sphs_validate gresho SNAPSHOT|DIR [--max-l1 X]
//   sphs_validate kelvin_helmholtz DIR [--fit T0 T1] [--max-linear-amplitude-error 0.25]
//       (the seeded mode's amplitude M(t) against the linear
//        initial-value problem of the set-up, kelvin_helmholtz_linear.hpp, at
//        every snapshot in [T0, T1]; --max-growth-error is the old name)
//   sphs_validate mixing DIR            (the inner-stripe gas spreads: mixing grows)
//   sphs_validate blob   DIR            (surviving cloud fraction vs t / t_KH)
//   sphs_validate sanity DIR [--min-time-bins N]
//       (every snapshot finite, rho, A, m, H > 0; N populated time bins)
//   sphs_validate pressure_equilibrium DIR [--from T] [--max-mean-pressure-error X]
//                 [--max-p99-pressure-error X] [--max-mach X]
//   sphs_validate scatter DIR [--max-fraction X]   (particles thrown across a contact)
//   sphs_validate energy_drift STATISTICS_FILE [--max-drift X] [--max-momentum-drift X]
//                 [--max-mass-drift X]      (alias: conservation)
//   CHECK1 ARGS --and CHECK2 ARGS ...   (several checks in one call, any of the forms)
//   sphs_validate compare PROBLEM METRIC FACTOR A:DIR_A B:DIR_B
//       (METRIC of run B must be >= FACTOR x that of run A: B is a documented
//        bad variant, e.g. the cold Sedov blast without the time-step limiter)
//   sphs_validate convergence PROBLEM METRIC MIN_ORDER N1:DIR1 N2:DIR2 ...
//       [--below N1:BDIR1 N2:BDIR2 ...]
//       (METRIC of PROBLEM at resolutions N_k; the order -d ln METRIC / d ln N
//        from a least-squares fit must be >= MIN_ORDER; e.g. the suite's
//        "sod L1_density 0.7" and "gresho L1_vphi 0.5"; with --below, METRIC
//        must also be below that of the baseline run BDIR_k at every N_k, e.g.
//        the suite's Gresho SPHS/HOCT4 below classic/cubic-48)
//
// A directory means its last snapshot (all of them for the time-series
// problems). Output: "name: value" lines (scripts may parse them).
//
// This file is the command-line front; the checks are in validate.hpp and the
// files it names.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "validate.hpp"

namespace sv = sphs::validation;
using sv::Options;

namespace {

int usage() {
  std::fprintf(stderr,
               "usage: sphs_validate "
               "sod|sedov|noh|gresho|kelvin_helmholtz|mixing|blob|sanity|pressure_equilibrium|"
               "scatter SNAPSHOT|DIR [--max-NAME VALUE] [--fit T0 T1] [--from T]\n"
               "       sphs_validate energy_drift|conservation STATISTICS_FILE [--max-drift X]\n"
               "                     [--max-momentum-drift X] [--max-mass-drift X]\n"
               "       CHECK1 ... --and CHECK2 ...  (several checks, worst exit status)\n"
               "       sphs_validate convergence PROBLEM METRIC MIN_ORDER N1:DIR1 N2:DIR2 ... "
               "[--below N1:BDIR1 ...]\n"
               "       sphs_validate compare PROBLEM METRIC FACTOR A:DIR_A B:DIR_B\n");
  return 2;
}

// One check: PROBLEM TARGET [options] in args[0..n).
int run_one(const std::vector<std::string>& args) {
  if (args.size() < 2) return usage();
  Options o;
  o.problem = args[0];
  o.target = args[1];
  for (std::size_t i = 2; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a.rfind("--max-", 0) == 0 && i + 1 < args.size()) {
      o.limits[a.substr(6)] = std::atof(args[++i].c_str());
    } else if (a.rfind("--min-", 0) == 0 && i + 1 < args.size()) {
      o.minimums[a.substr(6)] = std::atof(args[++i].c_str());
    } else if (a == "--fit" && i + 2 < args.size()) {
      o.fit0 = std::atof(args[++i].c_str());
      o.fit1 = std::atof(args[++i].c_str());
    } else if (a == "--from" && i + 1 < args.size()) {
      o.from = std::atof(args[++i].c_str());
    } else {
      return usage();
    }
  }
  const std::set<std::string> known = {"sod",
                                       "sedov",
                                       "noh",
                                       "gresho",
                                       "kelvin_helmholtz",
                                       "mixing",
                                       "blob",
                                       "sanity",
                                       "pressure_equilibrium",
                                       "scatter",
                                       "energy_drift",
                                       "conservation"};
  if (!known.count(o.problem)) return usage();
  sv::failed = false;
  sv::metrics.clear();
  try {
    sv::run_check(o);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sphs_validate: error: %s\n", e.what());
    return 1;
  }
  return sv::failed ? 1 : 0;
}

// convergence or compare (their own argument forms) in args.
int run_multi(std::vector<std::string> args, const char* program) {
  std::vector<char*> argv{const_cast<char*>(program)};
  for (std::string& a : args) argv.push_back(a.data());
  const int argc = static_cast<int>(argv.size());
  try {
    const int rc = args[0] == "convergence" ? sv::check_convergence(argc, argv.data())
                                            : sv::check_compare(argc, argv.data());
    return rc == 2 ? usage() : rc;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sphs_validate: error: %s\n", e.what());
    return 1;
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) return usage();
  // Checks separated by --and run one after the other; the exit status is the
  // worst of them (every check runs, so a log shows all the numbers).
  int rc = 0;
  std::vector<std::string> args;
  for (int i = 1; i <= argc; ++i) {
    if (i == argc || std::string(argv[i]) == "--and") {
      if (args.empty()) return usage();
      std::printf("=== %s\n", args[0].c_str());
      const bool multi = args[0] == "convergence" || args[0] == "compare";
      rc = std::max(rc, multi ? run_multi(args, argv[0]) : run_one(args));
      if (rc == 2) return rc;  // usage printed
      args.clear();
    } else {
      args.emplace_back(argv[i]);
    }
  }
  return rc;
}

namespace sphs::validation {

void run_check(const Options& o) {
  if (o.problem == "sod")
    check_sod(o);
  else if (o.problem == "sedov")
    check_sedov(o);
  else if (o.problem == "noh")
    check_noh(o);
  else if (o.problem == "gresho")
    check_gresho(o);
  else if (o.problem == "kelvin_helmholtz")
    check_kelvin_helmholtz(o, false);
  else if (o.problem == "mixing")
    check_kelvin_helmholtz(o, true);
  else if (o.problem == "blob")
    check_blob(o);
  else if (o.problem == "sanity")
    check_sanity(o);
  else if (o.problem == "pressure_equilibrium")
    check_pressure_equilibrium(o);
  else if (o.problem == "scatter")
    check_scatter(o);
  else if (o.problem == "energy_drift" || o.problem == "conservation")
    check_conservation(o);
  else
    throw std::runtime_error("unknown problem " + o.problem);
}

}  // namespace sphs::validation
