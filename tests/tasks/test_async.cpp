// Asynchronous tasks: a body starts work and returns a pending Completion; the successors run
// only once the work has ended (signalled by another thread, or seen by polling), and no thread
// waits for it meanwhile. Order, cancellation, skipping, repeated runs.
#include <gtest/gtest.h>
#include <sys/resource.h>

#include <atomic>
#include <chrono>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "busy_wait.hpp"
#include "network.hpp"
#include "random_graph.hpp"
#include "scheduler.hpp"

namespace sphs {
namespace {

using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

enum Type : int { kWork = 0, kAsync = 1 };

TaskNames async_names() {
  TaskNames names{{"work"}, {""}};
  EXPECT_EQ(names.add_type("async", TaskNames::asynchronous), kAsync);
  return names;
}

class BodyFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// (a) One thread: the event ends on another thread only once the independent tasks have run,
// which they can only do if the single thread is not held by the pending task.
TEST(AsyncTasks, OneThreadRunsOtherTasksWhileAnEventIsPending) {
  Scheduler scheduler(1);
  TaskGraph g(async_names());
  const TaskId write = g.add_task(kAsync, 0, 0, -1, 100.0);  // highest priority: runs first
  const TaskId after = g.add_task(kWork, 0, 0);
  g.add_dependency(write, after);
  constexpr int kIndependent = 20;
  for (int i = 0; i < kIndependent; ++i) g.add_task(kWork, 0, i + 1);
  g.finalize();

  std::atomic<long> clock{0};
  std::vector<long> start(g.size(), -1);
  std::atomic<int> independent_done{0};
  std::atomic<long> ended_at{-1};
  std::string written;  // plain data: the end of the event must happen before `after` reads it
  std::string seen_by_successor;
  std::thread writer;
  const auto t0 = Clock::now();
  const RunStatistics stats = scheduler.run(g, [&](const Task& t, int thread) -> Completion {
    EXPECT_EQ(thread, 0);
    start[static_cast<std::size_t>(t.id)] = clock.fetch_add(1);
    if (t.id == write) {
      CompletionHandle handle;
      writer = std::thread([&, handle] {
        // Had the run's only thread waited for this event, the 2 s deadline would pass first.
        const auto deadline = Clock::now() + 2s;
        while (independent_done.load() < kIndependent && Clock::now() < deadline)
          std::this_thread::sleep_for(1ms);
        std::this_thread::sleep_for(20ms);  // the run now has nothing to do but wait
        written = "file written";
        ended_at = clock.fetch_add(1);
        handle.complete();
      });
      return Completion::signalled(handle);
    }
    if (t.id == after) {
      seen_by_successor = written;
    } else {
      test::busy_wait(300us);
      ++independent_done;
    }
    return {};
  });
  const long returned = clock.fetch_add(1);
  const auto elapsed = Clock::now() - t0;
  writer.join();

  EXPECT_LT(elapsed, 1s);
  for (std::size_t i = 0; i < g.size(); ++i) {
    if (static_cast<TaskId>(i) == write || static_cast<TaskId>(i) == after) continue;
    EXPECT_GT(start[i], start[static_cast<std::size_t>(write)]) << "task " << i;
    EXPECT_LT(start[i], ended_at.load()) << "task " << i << " waited for the event";
  }
  EXPECT_GT(start[static_cast<std::size_t>(after)], ended_at.load());
  EXPECT_GT(returned, start[static_cast<std::size_t>(after)]);
  EXPECT_EQ(seen_by_successor, "file written");
  EXPECT_EQ(stats.executed, static_cast<std::int64_t>(g.size()));
  EXPECT_EQ(stats.of(kAsync, 0).pending, 1);
  EXPECT_GE(stats.of(kAsync, 0).pending_ns, 20'000'000);
}

// (b) Two threads, a random DAG where a sixth of the tasks are asynchronous: half end after a
// few polls, half when the network thread sets their flag. finish = when the body returned, or
// for a pending task when its poll returned true; every edge a -> b has finish(a) < start(b).
TEST(AsyncTasks, PolledEventsInARandomDagRespectEveryEdge) {
  Scheduler scheduler(2);
  for (unsigned seed = 1; seed <= 3; ++seed) {
    std::vector<std::pair<TaskId, TaskId>> edges;
    TaskGraph g = test::random_dag(1500, 4, seed, &edges, test::async_test_names());
    const std::size_t n = g.size();
    test::Network network(seed);
    std::atomic<long> clock{0};
    std::vector<long> start(n, -1), finish(n, -1);
    std::vector<std::atomic<int>> runs(n);
    std::vector<std::atomic<bool>> flag(n);
    std::vector<int> value(n, 0);  // written by the network before the flag, read by successors
    std::atomic<bool> in_poll{false};
    std::atomic<int> overlapping_polls{0}, polls_after_end{0}, asynchronous{0};
    const auto stats = scheduler.run(g, [&](const Task& t, int) -> Completion {
      const auto i = static_cast<std::size_t>(t.id);
      start[i] = clock.fetch_add(1);
      runs[i].fetch_add(1);
      const bool async = t.type == test::kOther && t.id % 3 == 0;
      if (!async) {
        finish[i] = clock.fetch_add(1);
        return {};
      }
      ++asynchronous;
      auto poll_once = [&, i](bool ended) {
        if (in_poll.exchange(true)) ++overlapping_polls;
        if (finish[i] >= 0) ++polls_after_end;
        if (ended) finish[i] = clock.fetch_add(1);
        in_poll.store(false);
        return ended;
      };
      if (t.id % 2 == 0) {
        const int k = 1 + t.id % 4;
        return Completion::polled([poll_once, k, polls = 0]() mutable {
          ++polls;
          return poll_once(polls >= k);
        });
      }
      network.post([&, i] {
        value[i] = static_cast<int>(i) * 2;
        flag[i].store(true, std::memory_order_release);
      });
      return Completion::polled(
          [&, poll_once, i] { return poll_once(flag[i].load(std::memory_order_acquire)); });
    });
    EXPECT_EQ(stats.executed, static_cast<std::int64_t>(n));
    EXPECT_GT(asynchronous.load(), 100);
    EXPECT_GT(stats.of_type(test::kOther).pending, 50);
    EXPECT_EQ(overlapping_polls.load(), 0);
    EXPECT_EQ(polls_after_end.load(), 0);
    for (std::size_t i = 0; i < n; ++i) ASSERT_EQ(runs[i].load(), 1) << "task " << i;
    for (auto [a, b] : edges)
      ASSERT_LT(finish[static_cast<std::size_t>(a)], start[static_cast<std::size_t>(b)])
          << g.describe(a) << " -> " << g.describe(b) << ", seed " << seed;
    for (std::size_t i = 0; i < n; ++i)
      if (flag[i].load()) {
        ASSERT_EQ(value[i], static_cast<int>(i) * 2);
      }
  }
}

// (c) A body throws while a signalled and a polled event are pending: both are asked to end
// early, run() waits for them, re-throws, and the same graph then runs normally.
TEST(AsyncTasks, ExceptionWhileEventsArePendingWaitsForThemAndRethrows) {
  for (int threads : {1, 2}) {
    Scheduler scheduler(threads);
    TaskGraph g(async_names());
    const TaskId sig = g.add_task(kAsync, 0, 0, -1, 100.0);
    const TaskId pol = g.add_task(kAsync, 0, 1, -1, 100.0);
    const TaskId sig_after = g.add_task(kWork, 0, 0);
    const TaskId pol_after = g.add_task(kWork, 0, 1);
    const TaskId thrower = g.add_task(kWork, 0, 2);
    g.add_dependency(sig, sig_after);
    g.add_dependency(pol, pol_after);
    for (int i = 0; i < 10; ++i) g.add_task(kWork, 0, 3 + i);
    g.finalize();

    for (bool fail : {true, false}) {
      std::vector<std::atomic<int>> runs(g.size());
      std::atomic<int> async_started{0}, cancel_calls{0};
      std::atomic<bool> writer_saw_cancel{false}, writer_done{false}, poll_cancelled{false};
      std::thread writer;
      auto body = [&](const Task& t, int) -> Completion {
        runs[static_cast<std::size_t>(t.id)].fetch_add(1);
        if (t.id == sig) {
          CompletionHandle handle;
          writer = std::thread([&, handle, fail] {
            // Ends early if asked to (a failed run); otherwise after a short write.
            const auto deadline = Clock::now() + (fail ? 5s : 5ms);
            while (!handle.cancel_requested() && Clock::now() < deadline)
              std::this_thread::sleep_for(200us);
            writer_saw_cancel = handle.cancel_requested();
            writer_done = true;
            handle.complete();
          });
          ++async_started;
          return Completion::signalled(handle);
        }
        if (t.id == pol) {
          ++async_started;
          return Completion::polled(
              [&, fail, polls = 0]() mutable { return fail ? poll_cancelled.load() : ++polls > 3; },
              [&] {
                ++cancel_calls;
                poll_cancelled = true;
              });
        }
        if (t.id == thrower && fail) {
          const auto deadline = Clock::now() + 2s;  // both events pending before the throw
          while (async_started.load() < 2 && Clock::now() < deadline) std::this_thread::yield();
          throw BodyFailure("h did not converge");
        }
        return {};
      };
      const auto t0 = Clock::now();
      if (fail) {
        try {
          scheduler.run(g, body);
          ADD_FAILURE() << "exception was swallowed";
        } catch (const BodyFailure& e) {
          EXPECT_STREQ(e.what(), "h did not converge");
        }
        EXPECT_TRUE(writer_done.load()) << "run() returned before the pending write ended";
        EXPECT_TRUE(writer_saw_cancel.load());
        EXPECT_EQ(cancel_calls.load(), 1);
        EXPECT_EQ(runs[static_cast<std::size_t>(sig_after)].load(), 0);
        EXPECT_EQ(runs[static_cast<std::size_t>(pol_after)].load(), 0);
      } else {
        const auto stats = scheduler.run(g, body);
        EXPECT_EQ(stats.executed, static_cast<std::int64_t>(g.size()));
        for (auto& r : runs) EXPECT_EQ(r.load(), 1);
        EXPECT_FALSE(writer_saw_cancel.load());
        EXPECT_EQ(cancel_calls.load(), 0);
      }
      EXPECT_LT(Clock::now() - t0, 1s) << threads << " threads, fail " << fail;
      if (writer.joinable()) writer.join();
    }
  }
}

// An event that ends with an error cancels the run like a throwing body: complete(error) and a
// poll that throws. Successors do not run; the graph runs normally afterwards.
TEST(AsyncTasks, ErrorsOfEventsCancelTheRun) {
  Scheduler scheduler(2);
  TaskGraph g(async_names());
  const TaskId a = g.add_task(kAsync, 0, 0);
  const TaskId b = g.add_task(kWork, 0, 0);
  g.add_dependency(a, b);
  g.finalize();
  for (int mode = 0; mode < 3; ++mode) {
    std::atomic<int> b_runs{0};
    std::thread writer;
    auto body = [&](const Task& t, int) -> Completion {
      if (t.id == b) {
        ++b_runs;
        return {};
      }
      if (mode == 0) {
        CompletionHandle handle;
        writer = std::thread([handle] {
          std::this_thread::sleep_for(2ms);
          handle.complete(std::make_exception_ptr(BodyFailure("disk full")));
          handle.complete();  // a later call changes nothing
        });
        return Completion::signalled(handle);
      }
      if (mode == 1)
        return Completion::polled([polls = 0]() mutable -> bool {
          if (++polls == 3) throw BodyFailure("MPI_ERR_TRUNCATE");
          return false;
        });
      return Completion::polled([polls = 0]() mutable { return ++polls > 2; });
    };
    if (mode < 2) {
      EXPECT_THROW(scheduler.run(g, body), BodyFailure) << "mode " << mode;
      EXPECT_EQ(b_runs.load(), 0);
    } else {
      EXPECT_EQ(scheduler.run(g, body).executed, 2);
      EXPECT_EQ(b_runs.load(), 1);
    }
    if (writer.joinable()) writer.join();
  }
}

// (d) A skipped asynchronous task is pass-through: no body, and a -> s -> b still orders a
// before b; an active asynchronous task in the same graph still defers its successors.
TEST(AsyncTasks, SkippedAsyncTasksArePassThrough) {
  Scheduler scheduler(2);
  TaskGraph g(async_names());
  const TaskId a = g.add_task(kWork, 0, 0);
  const TaskId s = g.add_task(kAsync, 0, 0);
  const TaskId b = g.add_task(kWork, 0, 0);
  const TaskId a2 = g.add_task(kWork, 0, 1);
  const TaskId s2 = g.add_task(kAsync, 0, 1);
  const TaskId b2 = g.add_task(kWork, 0, 1);
  g.add_dependency(a, s);
  g.add_dependency(s, b);
  g.add_dependency(a2, s2);
  g.add_dependency(s2, b2);
  g.finalize();
  g.set_skip(s, true);
  std::atomic<long> clock{0};
  std::vector<long> start(g.size(), -1), end(g.size(), -1);
  std::atomic<bool> s2_ended{false};
  test::Network network(5);
  const auto stats = scheduler.run(g, [&](const Task& t, int) -> Completion {
    start[static_cast<std::size_t>(t.id)] = clock.fetch_add(1);
    if (t.id == s2) {
      CompletionHandle handle;
      network.post([&, handle] {
        s2_ended = true;
        handle.complete();
      });
      return Completion::signalled(handle);
    }
    if (t.id == b2) {
      EXPECT_TRUE(s2_ended.load());
    }
    end[static_cast<std::size_t>(t.id)] = clock.fetch_add(1);
    return {};
  });
  EXPECT_EQ(start[static_cast<std::size_t>(s)], -1);
  EXPECT_LT(end[static_cast<std::size_t>(a)], start[static_cast<std::size_t>(b)]);
  EXPECT_EQ(stats.skipped, 1);
  EXPECT_EQ(stats.executed, 5);
  // All skipped: nothing runs, nothing pends.
  g.set_all_skipped(true);
  EXPECT_EQ(scheduler.run(g, [](const Task&, int) -> Completion { return {}; }).skipped, 6);
}

// (e) Repeated runs of one graph with changing activation, signalled and polled events mixed:
// counters are re-armed each time, every active task runs once, every edge is respected.
TEST(AsyncTasks, RepeatedRunsOfTheSameGraph) {
  Scheduler scheduler(2);
  std::vector<std::pair<TaskId, TaskId>> edges;
  TaskGraph g = test::random_dag(600, 3, 8, &edges, test::async_test_names());
  test::Network network(8);
  const std::size_t n = g.size();
  for (int step = 0; step < 12; ++step) {
    g.activate([step](const Task& t) { return (t.id + step) % (1 + step % 3) == 0; });
    std::atomic<long> clock{0};
    std::vector<long> start(n, -1), finish(n, -1);
    std::vector<std::atomic<int>> runs(n);
    const auto stats = scheduler.run(g, [&](const Task& t, int) -> Completion {
      const auto i = static_cast<std::size_t>(t.id);
      start[i] = clock.fetch_add(1);
      runs[i].fetch_add(1);
      if (t.type != test::kOther || t.id % 2 != 0) {
        finish[i] = clock.fetch_add(1);
        return {};
      }
      if ((t.id + step) % 4 == 0) {  // signalled; sometimes before the body even returns
        CompletionHandle handle;
        auto end = [&, i, handle] {
          finish[i] = clock.fetch_add(1);
          handle.complete();
        };
        if (t.id % 8 == 0)
          end();
        else
          network.post(end);
        return Completion::signalled(handle);
      }
      return Completion::polled([&, i, polls = 0]() mutable {
        if (++polls < 3) return false;
        finish[i] = clock.fetch_add(1);
        return true;
      });
    });
    EXPECT_EQ(stats.executed + stats.skipped, static_cast<std::int64_t>(n));
    for (std::size_t i = 0; i < n; ++i)
      ASSERT_EQ(runs[i].load(), g.task(static_cast<TaskId>(i)).skip ? 0 : 1) << "step " << step;
    for (auto [a, b] : edges)
      if (!g.task(a).skip && !g.task(b).skip) {
        ASSERT_LT(finish[static_cast<std::size_t>(a)], start[static_cast<std::size_t>(b)])
            << "step " << step;
      }
  }
}

TEST(AsyncTasks, PendingCompletionFromATypeNotMarkedAsynchronousIsAnError) {
  Scheduler scheduler(2);
  TaskGraph g(async_names());
  g.add_task(kWork, 0, 0);
  g.finalize();
  EXPECT_THROW(
      scheduler.run(g, [](const Task&, int) { return Completion::polled([] { return true; }); }),
      TaskGraphError);
  EXPECT_EQ(scheduler.run(g, [](const Task&, int) -> Completion { return {}; }).executed, 1);
}

// Profiling: the TaskRecord times the body; a CompletionRecord adds when the event ended.
TEST(AsyncTasks, ProfileRecordsTheBodyAndTheEndOfTheEvent) {
  Scheduler scheduler(2);
  TaskGraph g(async_names());
  const TaskId a = g.add_task(kAsync, 0, 4);
  g.add_dependency(a, g.add_task(kWork, 0, 4));
  g.finalize();
  TaskProfile profile;
  profile.set_step(3);
  test::Network writer(3);  // already running: the body only hands the write over
  const auto stats = scheduler.run(
      g,
      [&](const Task& t, int) -> Completion {
        if (t.id != a) return {};
        CompletionHandle handle;
        writer.post([handle] {
          std::this_thread::sleep_for(100ms);
          handle.complete();
        });
        return Completion::signalled(handle);
      },
      &profile);
  ASSERT_EQ(profile.completions().size(), 1u);
  const CompletionRecord& c = profile.completions()[0];
  EXPECT_EQ(c.task, a);
  EXPECT_EQ(c.step, 3);
  EXPECT_GE(c.end_ns - c.body_end_ns, 100'000'000);
  bool found = false;
  for (const TaskRecord& r : profile.records())
    if (r.task == a) {
      found = true;
      EXPECT_EQ(r.end_ns, c.body_end_ns);
      // The body only handed the write over (the bound leaves room for a loaded machine).
      EXPECT_LT(r.end_ns - r.start_ns, 50'000'000);
    }
  EXPECT_TRUE(found);
  EXPECT_NE(stats.summary(g.names()).find("pending"), std::string::npos);
  profile.clear();
  EXPECT_TRUE(profile.completions().empty());
}

// CPU time of the calling thread (with one thread, the run's only thread).
double thread_cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_THREAD, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

// Waiting for an event with nothing else to do backs off: the waiting thread uses a small part
// of a core, and the poll is called a bounded number of times.
TEST(AsyncTasks, IdleWaitForAPolledEventDoesNotBurnACore) {
  Scheduler scheduler(1);
  TaskGraph g(async_names());
  g.add_task(kAsync, 0, 0);
  g.finalize();
  std::atomic<bool> flag{false};
  std::atomic<int> polls{0};
  std::thread network([&] {
    std::this_thread::sleep_for(200ms);
    flag = true;
  });
  const double cpu0 = thread_cpu_seconds();
  const auto t0 = Clock::now();
  scheduler.run(g, [&](const Task&, int) {
    return Completion::polled([&] {
      ++polls;
      return flag.load();
    });
  });
  const double wall = std::chrono::duration<double>(Clock::now() - t0).count();
  const double cpu = thread_cpu_seconds() - cpu0;
  network.join();
  EXPECT_GE(wall, 0.19);
  EXPECT_LT(wall, 0.5);
  EXPECT_LT(cpu, 0.25 * wall) << polls.load() << " polls";
  EXPECT_LT(polls.load(), 3000);
}

}  // namespace
}  // namespace sphs
