#include "pending_events.hpp"

#include <algorithm>
#include <chrono>
#include <thread>

#include "task_profile.hpp"

namespace sphs::completion_detail {

void Wakeup::notify() {
  signalled.store(true, std::memory_order_release);
  // Taking the mutex orders this store against a waiter that checked `signalled` and is about
  // to sleep: it either sees the flag or is already waiting when notify_all runs.
  { std::lock_guard<std::mutex> lock(mutex); }
  cv.notify_all();
}

PendingEvents::PendingEvents() : wakeup_(std::make_shared<Wakeup>()) {}

bool PendingEvents::try_test(Pending& p) {
  try {
    if (!p.event->test()) return false;
  } catch (...) {
    p.error = std::current_exception();
  }
  p.end_ns = steady_ns();
  p.event.reset();
  return true;
}

bool PendingEvents::add(Pending& p) {
  p.event->watch(wakeup_);
  {
    std::unique_lock<std::mutex> lock(test_mutex_, std::try_to_lock);
    if (lock && try_test(p)) return true;
  }
  if (p.event->polled()) polled_.fetch_add(1, std::memory_order_relaxed);
  size_.fetch_add(1, std::memory_order_relaxed);
  std::lock_guard<std::mutex> lock(incoming_mutex_);
  incoming_.push_back(std::move(p));
  return false;
}

void PendingEvents::take_incoming() {
  std::lock_guard<std::mutex> lock(incoming_mutex_);
  for (Pending& p : incoming_) tested_.push_back(std::move(p));
  incoming_.clear();
}

void PendingEvents::test(std::vector<Pending>& ended, bool wait_turn) {
  std::unique_lock<std::mutex> lock(test_mutex_, std::defer_lock);
  if (wait_turn)
    lock.lock();
  else if (!lock.try_lock())
    return;
  const std::int64_t t0 = steady_ns();
  // Cleared before testing: an end signalled from here on makes the next round due again.
  wakeup_->signalled.exchange(false, std::memory_order_acq_rel);
  take_incoming();
  std::size_t kept = 0;
  std::int64_t polled_ended = 0;
  for (std::size_t i = 0; i < tested_.size(); ++i) {
    Pending& p = tested_[i];
    const bool polled = p.event->polled();
    if (try_test(p)) {
      polled_ended += polled ? 1 : 0;
      ended.push_back(std::move(p));
    } else if (kept != i) {
      tested_[kept++] = std::move(p);
    } else {
      ++kept;
    }
  }
  const auto count = static_cast<std::int64_t>(tested_.size() - kept);
  tested_.erase(tested_.begin() + static_cast<std::ptrdiff_t>(kept), tested_.end());
  polled_.fetch_sub(polled_ended, std::memory_order_relaxed);
  size_.fetch_sub(count, std::memory_order_relaxed);
  const std::int64_t t1 = steady_ns();
  next_round_ns_.store(t1 + std::max(kMinInterval, kSpacing * (t1 - t0)),
                       std::memory_order_relaxed);
}

void PendingEvents::cancel() {
  std::lock_guard<std::mutex> lock(test_mutex_);
  take_incoming();
  for (Pending& p : tested_) {
    try {
      p.event->cancel();
    } catch (...) {  // dropped: the run already reports the exception that cancelled it
    }
  }
  next_round_ns_.store(0, std::memory_order_relaxed);
}

void PendingEvents::idle_wait(Backoff& backoff) {
  if (backoff.yields < kYields) {
    ++backoff.yields;
    std::this_thread::yield();
    return;
  }
  std::unique_lock<std::mutex> lock(wakeup_->mutex);
  auto signalled = [this] { return wakeup_->signalled.load(std::memory_order_acquire); };
  if (polled_.load(std::memory_order_relaxed) > 0) {
    wakeup_->cv.wait_for(lock, std::chrono::nanoseconds(backoff.sleep_ns), signalled);
    backoff.sleep_ns = std::min(2 * backoff.sleep_ns, kLongestSleep);
  } else {
    wakeup_->cv.wait(lock, signalled);
  }
}

}  // namespace sphs::completion_detail
