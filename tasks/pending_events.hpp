// The scheduler's side table of asynchronous tasks whose work has not ended yet (internal to
// scheduler.hpp; completion.hpp is the public side). Kept out of Task and TaskGraph: only tasks
// whose body returned a pending Completion get an entry, for the length of one run.
//
// When events are tested (and why):
//  * between tasks, by whichever thread has just finished one, at most one thread at a time
//    (try-lock: a thread that finds another one testing goes on with its work) and spaced out
//    so that testing takes at most ~1/kSpacing of one thread's time: after a round of d ns the
//    next one is due kSpacing * d later (and never sooner than kMinInterval). A signalled end
//    makes a round due at once (its test is an atomic load);
//  * when the run has nothing else to do (only pending events left), by the thread that called
//    run(), with a back-off (idle_wait): kYields rounds separated by a yield (an MPI message
//    already in flight ends within microseconds), then timed sleeps from kFirstSleep doubling to
//    kLongestSleep. Doubling keeps the added latency below the time already waited, and the cap
//    keeps it under 0.25 ms while costing ~1% of a core (a few us of work per wake-up). A
//    signalled end wakes the sleeper at once; with only signalled events pending it sleeps until
//    one ends, without a timeout.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <memory>
#include <mutex>
#include <vector>

#include "completion.hpp"
#include "task_graph.hpp"

namespace sphs::completion_detail {

// Shared (shared_ptr) by the table and the handles of its signalled events, so that a
// complete() racing with the end of a run never touches freed memory.
struct Wakeup {
  void notify();  // any thread
  std::mutex mutex;
  std::condition_variable cv;
  std::atomic<bool> signalled{false};  // a watched signalled event ended since the last round
};

struct SignalState {
  enum : int { open, watched, ending, ended };
  std::atomic<int> state{open};
  std::atomic<bool> claimed{false};  // set by the first watch(): `wakeup` is written once
  std::atomic<bool> cancel_requested{false};
  std::exception_ptr error;        // written before `ended` is published
  std::shared_ptr<Wakeup> wakeup;  // written before `watched` is published
};

// A task whose event is pending, or (after it ended) what the scheduler needs to finish it.
struct Pending {
  std::unique_ptr<Event> event;  // null once ended
  TaskId task = -1;
  std::int32_t kind = 0;         // type * subtype_count + subtype (statistics)
  std::int64_t body_end_ns = 0;  // steady_ns() when the body returned
  std::int64_t end_ns = 0;       // steady_ns() when the end was seen
  std::exception_ptr error;      // the event ended with an error (poll threw, complete(error))
};

class PendingEvents {
 public:
  static constexpr std::int64_t kMinInterval = 10'000;  // ns between rounds during work
  static constexpr std::int64_t kSpacing = 20;
  static constexpr int kYields = 16;
  static constexpr std::int64_t kFirstSleep = 20'000;     // ns
  static constexpr std::int64_t kLongestSleep = 250'000;  // ns

  struct Backoff {
    int yields = 0;
    std::int64_t sleep_ns = kFirstSleep;
  };

  PendingEvents();

  // Takes over p.event (any thread). Tests it once at once unless another thread is testing
  // (a request may have ended already); returns true, with p.end_ns and p.error set, if it has
  // ended; otherwise p is moved into the table.
  bool add(Pending& p);
  std::int64_t size() const { return size_.load(std::memory_order_relaxed); }
  // Whether a round between tasks is worth it at steady time `now` (a few relaxed loads).
  bool due(std::int64_t now) const {
    return size() != 0 && (now >= next_round_ns_.load(std::memory_order_relaxed) ||
                           wakeup_->signalled.load(std::memory_order_relaxed));
  }
  // One round over every pending event; the ended ones are appended to `ended`. Skipped if
  // another thread is in a round, unless wait_turn.
  void test(std::vector<Pending>& ended, bool wait_turn);
  // The run is cancelled: every pending event is asked once to end early (Event::cancel).
  void cancel();
  // Nothing else to do: yields or sleeps according to `backoff` (see the top of this file).
  void idle_wait(Backoff& backoff);

 private:
  static bool try_test(Pending& p);  // true if ended (p.event released, end_ns/error set)
  void take_incoming();              // caller holds test_mutex_

  std::shared_ptr<Wakeup> wakeup_;
  std::mutex incoming_mutex_;
  std::vector<Pending> incoming_;  // added since the last round
  std::mutex test_mutex_;          // held by the thread testing (so polls never overlap)
  std::vector<Pending> tested_;    // guarded by test_mutex_
  std::atomic<std::int64_t> size_{0};
  std::atomic<std::int64_t> polled_{0};  // pending events whose end is seen only by testing
  std::atomic<std::int64_t> next_round_ns_{0};
};

}  // namespace sphs::completion_detail
