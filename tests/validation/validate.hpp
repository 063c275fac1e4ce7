// The parts of sphs_validate shared by its check families: the options of one
// check, the reported values and the failure flag, snapshot look-up, and the
// declarations of the checks (sphs_validate.cpp dispatches on the problem name).
#pragma once

#include <cmath>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "snapshot_reader.hpp"

namespace sphs::validation {

struct Options {
  std::string problem, target;
  std::map<std::string, double> limits;    // --max-xxx
  std::map<std::string, double> minimums;  // --min-xxx
  double fit0 = 0.3, fit1 = 1.0;
  double from = NAN;  // --from T: time-series limits apply to snapshots at t >= T
};

extern bool failed;                            // some value of the current check over its limit
extern std::map<std::string, double> metrics;  // every reported value of the current check

// Prints "name: value" and records it; a value over `limit` (if given) fails the check.
void report(const std::string& name, double value, double limit = NAN);
// The --max-KEY limit of the check, or `fallback`.
double limit(const Options& o, const std::string& key, double fallback);
// A snapshot file itself, or every snapshot of a directory (sorted).
std::vector<std::filesystem::path> snapshots(const std::string& target);
// The snapshot file itself, or the last snapshot of a directory.
Snapshot last(const std::string& target);
// Distance from `centre` and the radial velocity component.
void radial(const Snapshot& s, double centre, std::vector<double>& r, std::vector<double>& vr);

// Runs the check named by o.problem on o.target (throws on unknown names and bad input).
void run_check(const Options& o);

// The problems with analytic solutions (checks_analytic.cpp).
void check_sod(const Options& o);
void check_sedov(const Options& o);
void check_noh(const Options& o);
void check_gresho(const Options& o);
// The time series of the mixing problems (checks_mixing.cpp).
void check_kelvin_helmholtz(const Options& o, bool mixing_only);
void check_blob(const Options& o);
// The stability runs (checks_stability.cpp).
void check_sanity(const Options& o);
void check_pressure_equilibrium(const Options& o);
void check_scatter(const Options& o);
// Conservation from a statistics file (check_conservation.cpp).
void check_conservation(const Options& o);

// convergence and compare over several runs (sweeps.cpp), with main()'s argc/argv
// convention; 2 means a usage error.
int check_convergence(int argc, char** argv);
int check_compare(int argc, char** argv);

}  // namespace sphs::validation
