// Scheduler cost per task with empty bodies: what the task graph adds on top of the physics.
// Graph shapes: independent tasks (all roots), chains of 8 (the per-cell chains of the engine),
// a random DAG (up to 4 predecessors), the same DAG fully skipped (an inactive step), and the
// same DAG with a body returning Completion, never or for one task in 16 pending.
// Reported: items_per_second = tasks per second; 1e9 / that = ns per task (wall, all threads).
#include <benchmark/benchmark.h>

#include <random>

#include "scheduler.hpp"

namespace {

using namespace sphs;

TaskNames names(std::uint8_t flags = 0) {
  TaskNames n{{"work"}, {""}};
  if (flags) n.type_flags = {flags};
  return n;
}

TaskGraph independent(int n) {
  TaskGraph g(names());
  for (int i = 0; i < n; ++i) g.add_task(0, 0, i);
  g.finalize();
  return g;
}

TaskGraph chains(int n, int length) {
  TaskGraph g(names());
  for (int i = 0; i < n; ++i) {
    const TaskId t = g.add_task(0, 0, i / length);
    if (i % length != 0) g.add_dependency(t - 1, t);
  }
  g.finalize();
  return g;
}

TaskGraph random_dag(int n, std::uint8_t flags = 0) {
  std::mt19937 rng(42);
  TaskGraph g(names(flags));
  for (int i = 0; i < n; ++i) {
    const TaskId t = g.add_task(0, 0, i);
    for (unsigned k = 0, m = (i > 0) ? rng() % 5 : 0; k < m; ++k)
      g.add_dependency(static_cast<TaskId>(rng() % static_cast<unsigned>(i)), t);
  }
  g.finalize();
  return g;
}

// A body returning Completion: `every` > 0 makes one task in `every` asynchronous, ending at
// its second poll (an MPI request that completes almost at once); 0 never defers (the cost of
// the Completion-returning loop alone).
struct DeferringBody {
  int every = 0;
  Completion operator()(const Task& t, int) const {
    benchmark::DoNotOptimize(t.ci);
    if (every == 0 || t.id % every != 0) return {};
    return Completion::polled([polls = 0]() mutable { return ++polls >= 2; });
  }
};

template <class Body>
void run_graph(benchmark::State& state, TaskGraph& g, bool profile, Body body) {
  Scheduler scheduler(static_cast<int>(state.range(1)));
  TaskProfile prof;
  std::int64_t overhead = 0, executed = 0;
  for (auto _ : state) {
    const auto stats = scheduler.run(g, body, profile ? &prof : nullptr);
    overhead += stats.total_overhead_ns();
    executed += stats.executed;
    prof.clear();
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(g.size()));
  state.counters["ns_per_task"] = benchmark::Counter(
      static_cast<double>(state.iterations() * static_cast<std::int64_t>(g.size())),
      benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["overhead_ns_per_task"] =
      executed ? static_cast<double>(overhead) / static_cast<double>(executed) : 0.0;
}

void run_graph(benchmark::State& state, TaskGraph& g, bool profile) {
  run_graph(state, g, profile, [](const Task& t, int) { benchmark::DoNotOptimize(t.ci); });
}

void BM_Independent(benchmark::State& state) {
  TaskGraph g = independent(static_cast<int>(state.range(0)));
  run_graph(state, g, false);
}
void BM_Chains8(benchmark::State& state) {
  TaskGraph g = chains(static_cast<int>(state.range(0)), 8);
  run_graph(state, g, false);
}
void BM_RandomDag(benchmark::State& state) {
  TaskGraph g = random_dag(static_cast<int>(state.range(0)));
  run_graph(state, g, false);
}
void BM_RandomDagProfiled(benchmark::State& state) {
  TaskGraph g = random_dag(static_cast<int>(state.range(0)));
  run_graph(state, g, true);
}
void BM_RandomDagSkipped(benchmark::State& state) {
  TaskGraph g = random_dag(static_cast<int>(state.range(0)));
  g.set_all_skipped(true);
  run_graph(state, g, false);
}

void BM_RandomDagCompletionBody(benchmark::State& state) {
  TaskGraph g = random_dag(static_cast<int>(state.range(0)), TaskNames::asynchronous);
  run_graph(state, g, false, DeferringBody{0});
}
void BM_RandomDagAsync16(benchmark::State& state) {
  TaskGraph g = random_dag(static_cast<int>(state.range(0)), TaskNames::asynchronous);
  run_graph(state, g, false, DeferringBody{16});
}

#define SPHS_SCHED_ARGS \
  ->ArgsProduct({{10000, 100000}, {1, 2}})->Unit(benchmark::kMillisecond)->UseRealTime()
BENCHMARK(BM_Independent) SPHS_SCHED_ARGS;
BENCHMARK(BM_Chains8) SPHS_SCHED_ARGS;
BENCHMARK(BM_RandomDag) SPHS_SCHED_ARGS;
BENCHMARK(BM_RandomDagProfiled) SPHS_SCHED_ARGS;
BENCHMARK(BM_RandomDagSkipped) SPHS_SCHED_ARGS;
BENCHMARK(BM_RandomDagCompletionBody) SPHS_SCHED_ARGS;
BENCHMARK(BM_RandomDagAsync16) SPHS_SCHED_ARGS;

}  // namespace

BENCHMARK_MAIN();
