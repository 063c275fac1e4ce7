// A stand-in for the outside world of asynchronous tasks (an MPI progress engine, a file
// writer): ends the events handed to it from its own thread, in random order, a few tens of
// microseconds later.
#pragma once

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <random>
#include <thread>
#include <utility>
#include <vector>

namespace sphs::test {

class Network {
 public:
  explicit Network(unsigned seed) : rng_(seed), thread_([this] { loop(); }) {}
  Network(const Network&) = delete;
  Network& operator=(const Network&) = delete;
  ~Network() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      stop_ = true;
    }
    cv_.notify_all();
    thread_.join();
  }

  // `end` runs on the network's thread (e.g. handle.complete(), or setting a flag a poll reads).
  void post(std::function<void()> end) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      queue_.push_back(std::move(end));
    }
    cv_.notify_one();
  }

 private:
  void loop() {
    std::unique_lock<std::mutex> lock(mutex_);
    for (;;) {
      cv_.wait(lock, [this] { return stop_ || !queue_.empty(); });
      if (queue_.empty()) return;  // stopped, nothing left
      std::vector<std::function<void()>> batch;
      batch.swap(queue_);
      lock.unlock();
      std::shuffle(batch.begin(), batch.end(), rng_);
      for (auto& end : batch) {
        std::this_thread::sleep_for(std::chrono::microseconds(rng_() % 40));
        end();
      }
      lock.lock();
    }
  }

  std::mt19937 rng_;
  std::mutex mutex_;
  std::condition_variable cv_;
  std::vector<std::function<void()>> queue_;
  bool stop_ = false;
  std::thread thread_;  // last: starts once the members above exist
};

}  // namespace sphs::test
