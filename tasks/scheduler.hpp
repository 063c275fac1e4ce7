// Runs a finalized TaskGraph on N threads: every task starts as soon as all its predecessors
// have finished, with no barrier between task types.
//
// Why tbb::task_group (with our own atomic dependency counters) and not tbb::flow::graph:
//  * Skipping. Each step only a fraction of the tasks is active. With our counters a skipped
//    task is "done" the moment its counter reaches zero: the thread that released it walks its
//    successors inline, with no spawn and no message. A flow::graph would have to send a
//    continue_msg through every skipped node (one TBB task each), or be rebuilt per step.
//  * Cost per task. A flow::continue_node carries a mutex, a predecessor cache and a virtual
//    try_put per edge; our task is 48 bytes plus one std::atomic<int32_t>. Graphs are rebuilt
//    at every space rebuild with 10^4 - 10^5 tasks, so building must be cheap too.
//  * Priority. We order ready tasks by critical-path weight ourselves (below); flow::graph
//    offers only a coarse per-node priority that cannot be changed after construction.
//  * Dispatch. The body is a template functor inlined into the single loop that runs tasks:
//    one direct call per task, no std::function.
//  flow::graph would give us tracing tools and a simpler cancellation story; task_group gives
//  exceptions (the first one is re-thrown by wait() and cancels the group) just as well.
//
// Ready-task order (cheap approximation of SWIFT's per-queue max-heap on weight, the queues of
// QuickSched, Gonnet, Chalk & Schaller 2016, arXiv:1601.05384): when a task finishes, the
// successors it makes ready are ranked by priority; the best one runs next on the same thread
// without a spawn ("scheduler bypass": warm cache, no allocation), the others are spawned in
// increasing priority so that this thread's LIFO deque pops the best leftover first (thieves
// take the oldest, i.e. lower-priority, ones: a known imperfection, cheap).
// Roots are spawned highest priority first through a binary splitter (all threads get work
// within log2(roots) spawns) down to ranges of ~roots/(32 threads) run back to back.
//
// Counters: the counter of a task is set back to its in-degree the moment the task is
// dispatched (no other thread touches it again in this run), so consecutive runs of the same
// graph need no reset pass. A run cancelled by an exception leaves counters in an unknown
// state; the graph is then marked dirty and the next run resets all counters first.
//
// Thread index: tbb::this_task_arena::current_thread_index(), in [0, threads).
//
// Asynchronous tasks (completion.hpp): a body returning sphs::Completion may, for types marked
// TaskNames::asynchronous, return a pending one; the task then stays incomplete, without a
// thread, until its event ends, and only then are its successors released (by the thread that
// saw the end, as if it had just run the task). Events are kept in a side table
// (pending_events.hpp, which also says when they are tested and how the idle wait backs off);
// a signalled end is noticed at the next task boundary of any thread, or at once if the run has
// nothing else to do. run() returns when every task has completed, pending ones included.
// Cancellation: when a body (or an event, with its error) throws, no more tasks start, each
// pending event is asked once to end early (the cancel callable of Completion::polled,
// CompletionHandle::cancel_requested()), and run() waits for all of them to end before it
// re-throws: their work may write to memory that the caller frees once run() returns (an MPI
// receive buffer, the data being written), so they are never abandoned. Bodies returning void
// compile to exactly the loop they had before asynchronous tasks existed.
#pragma once

#include <oneapi/tbb/info.h>
#include <oneapi/tbb/task_arena.h>
#include <oneapi/tbb/task_group.h>

#include <algorithm>
#include <atomic>
#include <exception>
#include <memory>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "completion.hpp"
#include "pending_events.hpp"
#include "task_graph.hpp"
#include "task_profile.hpp"

#if defined(__SANITIZE_THREAD__)
#define SPHS_TSAN 1
#elif defined(__has_feature)
#if __has_feature(thread_sanitizer)
#define SPHS_TSAN 1
#endif
#endif
#if SPHS_TSAN
#include <sanitizer/tsan_interface.h>
#endif

namespace sphs {

// ThreadSanitizer builds (scripts/sanitize.sh tsan). The system libtbb is not instrumented, so
// TSan cannot see the two happens-before edges oneTBB guarantees: spawning a task happens
// before it runs, and the end of every task of a task_group happens before wait() returns. It
// then reports TBB's task objects (written by the spawning thread, read by the one that runs
// the task) and everything a task wrote that the caller reads after wait() as races. So every
// spawn goes through scheduler_detail::spawn: the TBB task is built and run in an
// uninstrumented unit (tsan_spawn.cpp, which calls fn(arg) and nothing else), the closure lives
// in a box of ours, and __tsan_release/__tsan_acquire restore exactly those two edges (box:
// spawn -> run; group: end of each task -> wait()). Other builds call group.run(f) directly.
namespace scheduler_detail {

#if SPHS_TSAN
// tsan_spawn.cpp (compiled without -fsanitize=thread): group.run([fn, arg] { fn(arg); }).
void run_uninstrumented(tbb::task_group& group, void (*fn)(void*), void* arg);
#endif

template <class F>
void spawn(tbb::task_group& group, F&& f) {
#if SPHS_TSAN
  struct Box {
    std::decay_t<F> f;
    tbb::task_group* group;
  };
  Box* box = new Box{std::forward<F>(f), &group};
  __tsan_release(box);
  run_uninstrumented(
      group,
      [](void* p) {
        __tsan_acquire(p);
        std::unique_ptr<Box> b(static_cast<Box*>(p));
        struct Finish {
          tbb::task_group* group;
          ~Finish() { __tsan_release(group); }  // also when f throws
        } finish{b->group};
        b->f();
      },
      box);
#else
  group.run(std::forward<F>(f));
#endif
}

// Call after group.wait() (returned or threw): every task of the group has ended.
inline void joined([[maybe_unused]] tbb::task_group& group) {
#if SPHS_TSAN
  __tsan_acquire(&group);
#endif
}

}  // namespace scheduler_detail

class Scheduler {
 public:
  // threads >= 1 (0 means all cores). More threads than cores are honoured (TBB's global limit
  // is raised for the rest of the process). Schedulers with the same thread count share one
  // tbb::task_arena that lives until the process ends (see scheduler.cpp for why); do not call
  // run() of two such schedulers concurrently from different threads.
  explicit Scheduler(int threads);
  ~Scheduler();
  Scheduler(const Scheduler&) = delete;
  Scheduler& operator=(const Scheduler&) = delete;

  int threads() const { return threads_; }

  // Runs every non-skipped task of `graph` once, calling body(const Task&, int thread) on the
  // arena's threads; body must be safe to call concurrently for tasks that have no path between
  // them. body returns void, or sphs::Completion when some task types are asynchronous (see
  // "Asynchronous tasks" above). Skipped tasks complete without the body and still order their
  // predecessors before their successors. If a body throws, the remaining tasks are cancelled
  // and the first exception is re-thrown here (the graph stays usable). If `profile` is given,
  // one record per executed task is added to it, with profile->step() as step (and one
  // CompletionRecord per task that was pending).
  // A body may itself use TBB parallelism (parallel_for ...); its thread may then pick up other
  // tasks of this graph while it waits, which is safe but makes their times overlap in the
  // statistics.
  template <class Body>
  RunStatistics run(TaskGraph& graph, Body&& body, TaskProfile* profile = nullptr);

  // Runs f() inside this scheduler's arena and waits for it, so that TBB
  // parallelism inside f (the space's rebuild, say) uses exactly this
  // scheduler's threads, not the machine's.
  template <class F>
  void execute(F&& f) {
    arena_->execute(std::forward<F>(f));
  }

 private:
  // One per arena slot, on its own cache lines: written only by the thread in that slot.
  struct alignas(64) ThreadState {
    std::int64_t busy_ns = 0;
    std::int64_t overhead_ns = 0;
    std::int64_t executed = 0;
    std::int64_t skipped = 0;
    std::vector<TaskTypeStatistics> by_kind;
    std::vector<TaskId> ready;  // successors made ready by the task just finished
    std::vector<TaskId> pass;   // skipped tasks whose successors are still to be released
    std::vector<TaskRecord>* records = nullptr;
    std::vector<completion_detail::Pending> ended;  // events this thread saw end, to finish
    std::vector<CompletionRecord> completions;      // profiled runs: the ends this thread saw
  };

  template <class Body>
  class Execution;

  void prepare(TaskGraph& graph, TaskProfile* profile);
  RunStatistics collect(const TaskGraph& graph, std::int64_t wall_ns, std::int64_t setup_ns) const;
  void hand_over_completions(TaskProfile* profile);
  static std::unique_ptr<completion_detail::Event> take_event(Completion& c) {
    return std::move(c.event_);
  }

  int threads_;
  tbb::task_arena* arena_;  // shared, never destroyed
  std::vector<ThreadState> state_;
  std::vector<TaskId> ready_roots_;
  // Created by the first run whose body returns Completion; empty between runs.
  std::unique_ptr<completion_detail::PendingEvents> events_;
};

// Convenience: a one-off scheduler (cheap: arenas are shared; per-thread buffers are not).
template <class Body>
RunStatistics run_tasks(TaskGraph& graph, Body&& body, int threads,
                        TaskProfile* profile = nullptr) {
  Scheduler scheduler(threads);
  return scheduler.run(graph, std::forward<Body>(body), profile);
}

// ------------------------------------------------------------------------------------------
// Implementation (a template because the body is inlined into the task loop).

template <class Body>
class Scheduler::Execution {
  using Result = std::invoke_result_t<Body&, const Task&, int>;
  struct NoResult {};

 public:
  static constexpr bool kAsync = std::is_same_v<Result, Completion>;
  static_assert(kAsync || std::is_void_v<Result>, "a task body returns void or sphs::Completion");

  Execution(Scheduler& s, TaskGraph& g, Body& body, TaskProfile* profile, tbb::task_group& group)
      : s_(s),
        graph_(g),
        events_(s.events_.get()),
        tasks_(g.tasks_.data()),
        succ_begin_(g.succ_begin_.data()),
        succ_(g.succ_.data()),
        in_degree_(g.in_degree_.data()),
        wait_(g.wait_.get()),
        body_(body),
        group_(group),
        subtype_count_(static_cast<int>(g.names_.subtypes.size())),
        profiled_(profile != nullptr),
        step_(profile ? profile->step() : 0),
        run_(profile ? profile->runs_++ : 0),
        epoch_ns_(profile ? profile->epoch_ns() : 0) {}

  // Releases one dependency of each successor of `t`; successors whose count reaches zero are
  // either skipped (completed here, their own successors released in turn) or appended to
  // `ts.ready`.
  void release_successors(TaskId t, ThreadState& ts) {
    release_list(t, ts);
    drain_pass(ts);
  }

  // Completes the skipped tasks queued in `ts.pass` (depth-first, no recursion).
  void drain_pass(ThreadState& ts) {
    while (!ts.pass.empty()) {
      const TaskId u = ts.pass.back();
      ts.pass.pop_back();
      release_list(u, ts);
    }
  }

  // A task whose counter is zero: skipped ones complete at once, others go to `ts.ready`.
  void make_ready(TaskId t, ThreadState& ts) {
    wait_[t].store(in_degree_[t], std::memory_order_relaxed);  // armed for the next run
    if (tasks_[t].skip) {
      ++ts.skipped;
      ts.pass.push_back(t);
    } else {
      ts.ready.push_back(t);
    }
  }

  // Runs `t`, then keeps running the best successor it made ready until none is left.
  void execute_chain(TaskId t) {
    const int thread = tbb::this_task_arena::current_thread_index();
    ThreadState& ts = s_.state_[static_cast<std::size_t>(thread)];
    std::int64_t mark = steady_ns();
    while (!cancelled_.load(std::memory_order_relaxed)) {
      const Task& task = tasks_[t];
      const std::int64_t start = steady_ns();
      ts.overhead_ns += start - mark;
      [[maybe_unused]] std::conditional_t<kAsync, Completion, NoResult> result;
      try {
        if constexpr (kAsync)
          result = body_(task, thread);
        else
          body_(task, thread);
      } catch (...) {
        cancelled_.store(true, std::memory_order_relaxed);
        throw;  // captured by the task_group, re-thrown by wait() in run()
      }
      const std::int64_t end = steady_ns();
      ts.busy_ns += end - start;
      ++ts.executed;
      auto& kind = ts.by_kind[static_cast<std::size_t>(task.type * subtype_count_ + task.subtype)];
      ++kind.count;
      kind.total_ns += end - start;
      if (ts.records)
        ts.records->push_back(TaskRecord{step_, start - epoch_ns_, end - epoch_ns_, task.ci,
                                         task.cj, task.type, task.subtype,
                                         static_cast<std::int32_t>(thread), t, run_});
      mark = end;

      ts.ready.clear();
      if constexpr (kAsync) {
        if (result.pending())
          defer(t, result, end, ts);
        else
          release_successors(t, ts);
        if (events_->due(end)) test_events(ts, /*wait_turn=*/false);
      } else {
        release_successors(t, ts);
      }
      if (ts.ready.empty()) break;
      t = take_best_and_spawn_rest(ts.ready);
    }
    ts.overhead_ns += steady_ns() - mark;
  }

  // Spawns ready[lo, hi) in a binary tree of spawns down to ranges of `grain` tasks, which the
  // thread that gets them runs one after the other (saves one TBB task per root; ~150 ns each).
  void spawn_range(const TaskId* ready, std::size_t lo, std::size_t hi, std::size_t grain) {
    while (hi - lo > grain) {
      const std::size_t mid = lo + (hi - lo) / 2;
      scheduler_detail::spawn(
          group_, [this, ready, mid, hi, grain] { spawn_range(ready, mid, hi, grain); });
      hi = mid;
    }
    for (std::size_t i = lo; i < hi && !cancelled_.load(std::memory_order_relaxed); ++i)
      execute_chain(ready[i]);
  }

  // The thread that called run(), in the arena: waits for the spawned work; while events are
  // pending, tests them (backing off when none ends) and spawns the tasks they release; after
  // a cancellation, asks the pending events once to end early and still waits for each.
  // Re-throws the first exception (of a body or an event) once every task has completed.
  void wait_all(ThreadState& ts) {
    std::exception_ptr error;
    bool cancel_sent = false;
    completion_detail::PendingEvents::Backoff backoff;
    for (;;) {
      try {
        group_.wait();
      } catch (...) {
        if (!error) error = std::current_exception();
        cancelled_.store(true, std::memory_order_relaxed);
      }
      scheduler_detail::joined(group_);
      if (events_->size() == 0) break;
      if (cancelled_.load(std::memory_order_relaxed) && !cancel_sent) {
        events_->cancel();
        cancel_sent = true;
      }
      ts.ready.clear();
      bool ended = true;
      try {
        ended = test_events(ts, /*wait_turn=*/true);
      } catch (...) {
        if (!error) error = std::current_exception();
      }
      if (!ended) {
        events_->idle_wait(backoff);
        continue;
      }
      backoff = {};
      if (cancelled_.load(std::memory_order_relaxed)) continue;
      // Lowest priority first, so that the LIFO deque of whichever thread runs them pops the
      // best one first.
      std::sort(ts.ready.begin(), ts.ready.end(),
                [this](TaskId a, TaskId b) { return tasks_[a].priority < tasks_[b].priority; });
      for (TaskId r : ts.ready) scheduler_detail::spawn(group_, [this, r] { execute_chain(r); });
    }
    if (error) std::rethrow_exception(error);
  }

  std::atomic<bool> cancelled_{false};

 private:
  // t's body started work that ends later: its successors wait for the event, in the table.
  void defer(TaskId t, Completion& result, std::int64_t body_end, ThreadState& ts) {
    const Task& task = tasks_[t];
    if (!graph_.names_.is_asynchronous(task.type)) {
      cancelled_.store(true, std::memory_order_relaxed);
      throw TaskGraphError("Scheduler::run: the body of " + graph_.describe(t) +
                           " returned a pending Completion, but its type is not marked"
                           " TaskNames::asynchronous");
    }
    completion_detail::Pending p;
    p.event = take_event(result);
    p.task = t;
    p.kind = task.type * subtype_count_ + task.subtype;
    p.body_end_ns = body_end;
    if (events_->add(p)) {
      ts.ended.clear();
      ts.ended.push_back(std::move(p));
      finish_ended(ts);
    }
  }

  // One round over the pending events; true if any ended (their successors are in ts.ready).
  bool test_events(ThreadState& ts, bool wait_turn) {
    ts.ended.clear();
    events_->test(ts.ended, wait_turn);
    if (ts.ended.empty()) return false;
    finish_ended(ts);
    return true;
  }

  // Completes the tasks of ts.ended: statistics, profile, successors released into ts.ready
  // (not in a cancelled run). The first error among them cancels the run and is thrown.
  void finish_ended(ThreadState& ts) {
    std::exception_ptr error;
    for (completion_detail::Pending& p : ts.ended) {
      auto& kind = ts.by_kind[static_cast<std::size_t>(p.kind)];
      ++kind.pending;
      kind.pending_ns += p.end_ns - p.body_end_ns;
      if (profiled_)
        ts.completions.push_back(
            CompletionRecord{step_, p.body_end_ns - epoch_ns_, p.end_ns - epoch_ns_, p.task, run_});
      if (p.error) {
        if (!error) error = p.error;
      } else if (!cancelled_.load(std::memory_order_relaxed)) {
        release_successors(p.task, ts);
      }
    }
    ts.ended.clear();
    if (error) {
      cancelled_.store(true, std::memory_order_relaxed);
      std::rethrow_exception(error);
    }
  }

  void release_list(TaskId t, ThreadState& ts) {
    for (std::int32_t e = succ_begin_[t], end = succ_begin_[t + 1]; e < end; ++e) {
      const TaskId s = succ_[e];
      // acq_rel: the last predecessor to finish sees (acquires) the writes of all the others.
      if (wait_[s].fetch_sub(1, std::memory_order_acq_rel) == 1) make_ready(s, ts);
    }
  }

  TaskId take_best_and_spawn_rest(std::vector<TaskId>& ready) {
    if (ready.size() == 1) return ready[0];
    auto by_priority = [this](TaskId a, TaskId b) {
      return tasks_[a].priority < tasks_[b].priority;
    };
    std::sort(ready.begin(), ready.end(), by_priority);  // usually a handful of tasks
    const TaskId best = ready.back();
    for (std::size_t i = 0; i + 1 < ready.size(); ++i) {
      const TaskId r = ready[i];
      scheduler_detail::spawn(group_, [this, r] { execute_chain(r); });
    }
    return best;
  }

  Scheduler& s_;
  const TaskGraph& graph_;
  completion_detail::PendingEvents* events_;  // null unless kAsync
  const Task* tasks_;
  const std::int32_t* succ_begin_;
  const TaskId* succ_;
  const std::int32_t* in_degree_;
  std::atomic<std::int32_t>* wait_;
  Body& body_;
  tbb::task_group& group_;
  int subtype_count_;
  bool profiled_;
  std::int64_t step_;
  std::int32_t run_;
  std::int64_t epoch_ns_;
};

template <class Body>
RunStatistics Scheduler::run(TaskGraph& graph, Body&& body, TaskProfile* profile) {
  if (!graph.finalized()) throw TaskGraphError("Scheduler::run: graph is not finalized");
  const std::int64_t t0 = steady_ns();
  prepare(graph, profile);
  std::int64_t t_parallel = 0, t_joined = 0;
  using BodyType = std::remove_reference_t<Body>;
  if constexpr (Execution<BodyType>::kAsync)
    if (!events_) events_ = std::make_unique<completion_detail::PendingEvents>();
  try {
    arena_->execute([&] {
      tbb::task_group group;
      Execution<BodyType> ex(*this, graph, body, profile, group);
      // Roots: skipped ones complete here (serially, cheap), the rest are spawned.
      ThreadState& ts = state_[static_cast<std::size_t>(
          std::max(0, tbb::this_task_arena::current_thread_index()))];
      ts.ready.clear();
      for (TaskId r : graph.roots()) ex.make_ready(r, ts);
      ex.drain_pass(ts);
      ready_roots_.assign(ts.ready.begin(), ts.ready.end());
      std::stable_sort(ready_roots_.begin(), ready_roots_.end(), [&](TaskId a, TaskId b) {
        return graph.task(a).priority > graph.task(b).priority;
      });
      t_parallel = steady_ns();
      // ~32 root ranges per thread: enough to balance, few enough to keep spawns rare.
      const std::size_t grain =
          std::max<std::size_t>(1, ready_roots_.size() / (32 * static_cast<std::size_t>(threads_)));
      if (!ready_roots_.empty())
        scheduler_detail::spawn(group, [&ex, this, grain] {
          ex.spawn_range(ready_roots_.data(), 0, ready_roots_.size(), grain);
        });
      if constexpr (Execution<BodyType>::kAsync) {
        ex.wait_all(ts);
      } else {
        try {
          group.wait();
        } catch (...) {
          scheduler_detail::joined(group);
          throw;
        }
        scheduler_detail::joined(group);
      }
      t_joined = steady_ns();
    });
  } catch (...) {
    graph.counters_dirty_ = true;
    if constexpr (Execution<BodyType>::kAsync) hand_over_completions(profile);
    throw;
  }
  if constexpr (Execution<BodyType>::kAsync) hand_over_completions(profile);
  const std::int64_t t1 = steady_ns();
  RunStatistics stats = collect(graph, t1 - t0, (t_parallel - t0) + (t1 - t_joined));
  if (stats.executed + stats.skipped != static_cast<std::int64_t>(graph.size())) {
    graph.counters_dirty_ = true;
    throw std::logic_error("Scheduler::run: " + std::to_string(stats.executed + stats.skipped) +
                           " of " + std::to_string(graph.size()) +
                           " tasks completed (corrupt dependency counters)");
  }
  return stats;
}

}  // namespace sphs
