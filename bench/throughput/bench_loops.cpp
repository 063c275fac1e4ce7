// Loop throughput benchmark (the throughput table of docs/trade.md): a periodic uniform
// lattice (default 64^3) at rest, one configuration at a time. Times each
// neighbour loop (density, gradient, force) separately from the task profile
// of one step on one thread, and the whole step on 1 and 2 threads, and prints
// machine-readable lines for bench/trade/trade.py:
//
//   loop,SCHEME,KERNEL,N,LOOP,cpu_seconds_per_pass,interactions_per_pass,candidates_per_pass,
//        tasks,wall_seconds_per_pass
//   step,SCHEME,KERNEL,N,THREADS,wall_seconds_per_step,particles,interactions,candidates,
//        cpu_seconds_per_step
//   other,SCHEME,KERNEL,N,TYPE,wall_seconds_per_step  (ghost, kicks, drift, ... on 1 thread)
//
// CPU time (getrusage, user + system, all threads) besides wall time: the
// machine is shared, and a descheduled thread inflates wall-clock task
// durations but not the CPU time. A loop's CPU time is the step's CPU time times
// the loop's share of the step's wall time (task durations from the profile).
//
//   bench_loops [--side 64] [--steps 2] [--config SCHEME:KERNEL:N]...
//
// Interactions per loop pass: on a lattice at rest every particle has the same
// neighbours and, once H has converged at start-up, the same H, so each loop
// pass (density, gradient, force) examines and accepts the same pairs; the
// per-step LoopCounts divided by the number of passes is exact. The benchmark
// checks that no ghost re-iteration happened (one density pass per step).
#include <sys/resource.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>
#include <string>
#include <vector>

#include "runner/factory.hpp"
#include "runner/simulation.hpp"
#include "task_graph.hpp"
#include "task_profile.hpp"

namespace {

using namespace sphs;

ParticleData lattice(int side, const FieldSet& fields) {
  const std::size_t n = static_cast<std::size_t>(side) * side * side;
  ParticleData p(n, fields);
  std::size_t k = 0;
  for (int a = 0; a < side; ++a)
    for (int b = 0; b < side; ++b)
      for (int c = 0; c < side; ++c, ++k) {
        const int idx[3] = {a, b, c};
        for (int d = 0; d < 3; ++d) p.at(Field::position, k, d) = (idx[d] + 0.5) / side;
        p.at(Field::mass, k) = 1.0 / double(n);
        p.at(Field::entropy, k) = 1.0;
        p.id()[k] = static_cast<std::int64_t>(k + 1);
      }
  return p;
}

struct Config {
  std::string scheme, kernel;
  double neighbours;
};

std::unique_ptr<Simulation> make(const Config& cfg, int side, int threads) {
  SchemeChoice c;
  c.dimension = 3;
  c.scheme = cfg.scheme;
  c.kernel = cfg.kernel;
  c.eos = EquationOfState::ideal_gas(5.0 / 3.0);
  Box box;
  box.dimension = 3;
  box.periodic = true;
  ParticleData p = lattice(side, scheme_fields(c));
  const double n = double(p.size());
  const double H = std::cbrt(cfg.neighbours / (4.0 / 3.0 * M_PI * n));  // N_H = V_3 H^3 n
  for (std::size_t i = 0; i < p.size(); ++i) p.at(Field::smoothing_length, i) = H;
  EngineSettings es;
  es.threads = threads;
  es.smoothing.neighbours = cfg.neighbours;
  es.smoothing.tolerance = 1e-4;
  es.time.time_end = 1.0;
  es.time.dt_max = 1e-3;
  auto sim = make_simulation(c, std::move(p), box, es);
  sim->start(true);
  return sim;
}

double cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * double(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

void measure(const Config& cfg, int side, int steps) {
  const char* s = cfg.scheme.c_str();
  const char* k = cfg.kernel.c_str();
  const double N = cfg.neighbours;
  for (int threads = 1; threads <= 2; ++threads) {
    auto sim = make(cfg, side, threads);
    TaskProfile profile;
    double wall = 0.0, cpu = 0.0;
    LoopCounts counts;
    for (int step = 0; step < steps; ++step) {
      // Profile only the last step on one thread: the profile itself costs a little.
      if (threads == 1 && step == steps - 1) sim->set_profile(&profile);
      const double cpu0 = cpu_seconds();
      const StepReport rep = sim->step();
      const double step_cpu = cpu_seconds() - cpu0;
      cpu += step_cpu;
      if (threads == 1 && step == steps - 1) {
        sim->set_profile(nullptr);
        const TaskNames names = sim->task_names();
        // Loop time per subtype and executed tasks per subtype, against the graph's.
        std::map<int, double> loop_seconds, other_seconds;
        std::map<int, long> executed, held;
        for (const TaskRecord& r : profile.records()) {
          const double dt = double(r.end_ns - r.start_ns) * 1e-9;
          if (r.subtype != 0) {
            loop_seconds[r.subtype] += dt;
            ++executed[r.subtype];
          } else {
            other_seconds[r.type] += dt;
          }
        }
        const TaskGraph& g = sim->graph();
        for (TaskId t = 0; t < static_cast<TaskId>(g.size()); ++t)
          if (g.task(t).subtype != 0) ++held[g.task(t).subtype];
        // Passes of each loop in this step (1 unless a ghost re-ran the density).
        double passes = 0.0;
        for (const auto& [sub, n] : executed) passes += double(n) / double(held[sub]);
        const double inter = double(rep.counts.interactions) / passes;
        const double cand = double(rep.counts.candidates) / passes;
        for (const auto& [sub, secs] : loop_seconds) {
          const double p = double(executed[sub]) / double(held[sub]);
          const double cpu_pass = step_cpu * secs / rep.wall_seconds / p;
          std::printf("loop,%s,%s,%g,%s,%.6g,%.6g,%.6g,%ld,%.6g\n", s, k, N,
                      std::string(names.subtype(sub)).c_str(), cpu_pass, inter, cand, executed[sub],
                      secs / p);
        }
        for (const auto& [type, secs] : other_seconds)
          std::printf("other,%s,%s,%g,%s,%.6g\n", s, k, N, std::string(names.type(type)).c_str(),
                      secs);
      }
      wall += rep.wall_seconds;
      counts += rep.counts;
    }
    std::printf("step,%s,%s,%g,%d,%.6g,%zu,%.6g,%.6g,%.6g\n", s, k, N, threads, wall / steps,
                sim->particles().size(), double(counts.interactions) / steps,
                double(counts.candidates) / steps, cpu / steps);
    std::fflush(stdout);
  }
}

}  // namespace

int main(int argc, char** argv) {
  int side = 64, steps = 2;
  std::vector<Config> configs;
  for (int a = 1; a + 1 < argc; a += 2) {
    if (!std::strcmp(argv[a], "--side")) {
      side = std::atoi(argv[a + 1]);
    } else if (!std::strcmp(argv[a], "--steps")) {
      steps = std::atoi(argv[a + 1]);
    } else if (!std::strcmp(argv[a], "--config")) {
      // SCHEME:KERNEL:N
      const std::string v = argv[a + 1];
      const auto c1 = v.find(':'), c2 = v.rfind(':');
      if (c1 == std::string::npos || c2 == c1) {
        std::fprintf(stderr, "bench_loops: --config wants SCHEME:KERNEL:N, got %s\n", v.c_str());
        return 2;
      }
      configs.push_back(
          {v.substr(0, c1), v.substr(c1 + 1, c2 - c1 - 1), std::atof(v.substr(c2 + 1).c_str())});
    } else {
      std::fprintf(stderr, "bench_loops: unknown option %s\n", argv[a]);
      return 2;
    }
  }
  if (configs.empty()) configs = {{"classic", "cubic", 48.0}, {"sphs", "hoct4", 442.0}};
  for (const Config& c : configs) measure(c, side, steps);
  return 0;
}
