// Replay of a measured run: predicts the time of the same task graph on P threads by list
// scheduling (Graham 1969) with the measured task durations, greedy by critical-path priority,
// so that scaling beyond this 2-core machine can be judged.
//
// The model ignores scheduler overhead, memory bandwidth and cache effects: each task keeps its
// measured duration on any P. Tasks with zero cost (skipped, or not run in the profiled step)
// complete instantly without occupying a thread. Bounds that any prediction obeys:
//   speed-up(P) <= P  and  speed-up(P) <= total work / critical path.
// scripts/replay_profile.py does the same from the CSV files (profile + write_graph_csv).
#pragma once

#include <span>
#include <string>
#include <vector>

#include "task_graph.hpp"
#include "task_profile.hpp"

namespace sphs {

struct ReplayRow {
  int threads = 1;
  double makespan = 0.0;  // predicted time on `threads` threads (unit of the costs)
  double speedup = 1.0;   // total work / makespan
  double efficiency = 1.0;
};

struct ReplayPrediction {
  double total_work = 0.0;     // sum of costs (= time on one thread)
  double critical_path = 0.0;  // longest chain of costs (= time on infinitely many threads)
  std::vector<ReplayRow> rows;
  std::string table() const;  // printable, one row per thread count
};

// Predicted makespan of `graph` (finalized) on `threads` threads with per-task `costs`
// (costs.size() == graph.size(), >= 0).
double list_schedule_makespan(const TaskGraph& graph, std::span<const double> costs, int threads);

// Rows for threads = 1, 2, 4, ..., max_threads.
ReplayPrediction predict_speedup(const TaskGraph& graph, std::span<const double> costs,
                                 int max_threads = 128);

// Per-task measured durations (ns) from the records of one run of this graph (records carry
// task ids and the run index, see TaskProfile::runs()); tasks without a record get 0.
// run < 0: all runs of `step`; step < 0 too: everything (durations summed per task).
std::vector<double> measured_costs(const TaskGraph& graph, std::span<const TaskRecord> records,
                                   long long step = -1, int run = -1);

}  // namespace sphs
