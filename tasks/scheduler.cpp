#include "scheduler.hpp"

#include <oneapi/tbb/global_control.h>

#include <algorithm>
#include <map>
#include <mutex>

namespace sphs {

namespace {

// Arenas are shared per thread count and never destroyed. Measured with oneTBB 2021.8 on the
// 2-core machine: a new arena created after another one was destroyed often got no worker
// thread for its first runs (the second thread joined after 0.2 s or more, or not at all for
// several runs), which serialised short runs. Keeping one arena per thread count alive for the
// whole process avoids that and also saves the arena start-up per Scheduler. They are leaked
// on purpose: destroying arenas during static destruction races with TBB's own shutdown.
struct ArenaRegistry {
  std::mutex mutex;
  std::map<int, tbb::task_arena*> arenas;
  tbb::global_control* parallelism = nullptr;  // raised limit when more threads than cores
  std::size_t parallelism_value = 0;
};

ArenaRegistry& registry() {
  static ArenaRegistry* r = new ArenaRegistry;
  return *r;
}

tbb::task_arena& shared_arena(int threads) {
  ArenaRegistry& r = registry();
  std::lock_guard<std::mutex> lock(r.mutex);
  // TBB caps its worker pool at the core count; a user asking for more threads (e.g. to test
  // oversubscription) gets them only with a raised global limit. It stays raised (and only
  // grows) for the life of the process.
  const auto wanted = static_cast<std::size_t>(threads);
  if (wanted > static_cast<std::size_t>(tbb::info::default_concurrency()) &&
      wanted > r.parallelism_value) {
    auto* previous = r.parallelism;
    r.parallelism = new tbb::global_control(tbb::global_control::max_allowed_parallelism, wanted);
    delete previous;  // the new, larger limit is already active
    r.parallelism_value = wanted;
  }
  auto [it, inserted] = r.arenas.try_emplace(threads, nullptr);
  if (inserted) it->second = new tbb::task_arena(threads);
  return *it->second;
}

}  // namespace

Scheduler::Scheduler(int threads) {
  if (threads < 0) throw std::invalid_argument("Scheduler: threads must be >= 0");
  threads_ = threads == 0 ? tbb::info::default_concurrency() : threads;
  arena_ = &shared_arena(threads_);
  state_.resize(static_cast<std::size_t>(threads_));
}

Scheduler::~Scheduler() = default;

void Scheduler::prepare(TaskGraph& graph, TaskProfile* profile) {
  if (graph.counters_dirty_) graph.reset_counters();
  const std::size_t kinds = graph.names_.types.size() * graph.names_.subtypes.size();
  if (profile) profile->ensure_threads(threads_);
  for (std::size_t i = 0; i < state_.size(); ++i) {
    ThreadState& ts = state_[i];
    ts.busy_ns = ts.overhead_ns = ts.executed = ts.skipped = 0;
    ts.by_kind.assign(kinds, TaskTypeStatistics{});
    ts.ready.clear();
    ts.pass.clear();
    ts.ended.clear();
    ts.completions.clear();
    ts.records = profile ? &profile->thread_buffer(static_cast<int>(i)) : nullptr;
    // Grow the record buffers here rather than inside the timed task loop (a reallocation of
    // 10^5 records would show up as a scheduler hiccup); twice the fair share covers imbalance.
    if (ts.records)
      ts.records->reserve(ts.records->size() + 2 * graph.size() / state_.size() + 256);
  }
}

void Scheduler::hand_over_completions(TaskProfile* profile) {
  if (!profile) return;
  auto& all = profile->completions_;
  const std::size_t first = all.size();
  for (ThreadState& ts : state_) {
    all.insert(all.end(), ts.completions.begin(), ts.completions.end());
    ts.completions.clear();
  }
  std::sort(
      all.begin() + static_cast<std::ptrdiff_t>(first), all.end(),
      [](const CompletionRecord& a, const CompletionRecord& b) { return a.end_ns < b.end_ns; });
}

RunStatistics Scheduler::collect(const TaskGraph& graph, std::int64_t wall_ns,
                                 std::int64_t setup_ns) const {
  RunStatistics r;
  r.threads = threads_;
  r.type_count = static_cast<int>(graph.names_.types.size());
  r.subtype_count = static_cast<int>(graph.names_.subtypes.size());
  r.runs = 1;
  r.wall_ns = wall_ns;
  r.setup_ns = setup_ns;
  r.by_kind.assign(static_cast<std::size_t>(r.type_count * r.subtype_count), {});
  for (const ThreadState& ts : state_) {
    r.executed += ts.executed;
    r.skipped += ts.skipped;
    r.busy_ns.push_back(ts.busy_ns);
    r.overhead_ns.push_back(ts.overhead_ns);
    r.idle_ns.push_back(std::max<std::int64_t>(0, wall_ns - ts.busy_ns - ts.overhead_ns));
    for (std::size_t k = 0; k < r.by_kind.size(); ++k) {
      r.by_kind[k].count += ts.by_kind[k].count;
      r.by_kind[k].total_ns += ts.by_kind[k].total_ns;
      r.by_kind[k].pending += ts.by_kind[k].pending;
      r.by_kind[k].pending_ns += ts.by_kind[k].pending_ns;
    }
  }
  return r;
}

}  // namespace sphs
