// One pass of the task graph: what the driver decided before running it (which
// particles and cells are active, what the pass does) and what the tasks report
// back (the interaction lists no longer hold, a particle failed).
#pragma once

#include <atomic>
#include <cstddef>
#include <mutex>
#include <string>
#include <vector>

#include "hydro/loops.hpp"
#include "particles/particle_set.hpp"
#include "timeline/time_line.hpp"

namespace sphs {

// density_only: density + ghost (start-up); hydro_only: every neighbour loop, no
// kicks (snapshots, tests); init: the first full pass (loops, time steps, kick1);
// step: one step (kick2 closes, kick1 opens); final_step: the last step (no new steps).
enum class PassKind { density_only, hydro_only, init, step, final_step };

struct PassState {
  PassKind kind = PassKind::step;
  integertime_t now = 0;             // the current integer time
  bool all_active = false;           // every particle counts as active (start-up, snapshots)
  ParticleSet* particles = nullptr;  // what the tasks work on: the run's, or a snapshot copy
  bool on_run_particles = true;      // false on a snapshot copy (no validity checks)

  // Per task cell (index into Space::task_cells()), set by the driver:
  std::vector<char> active;      // a particle of any species is active
  std::vector<char> gas_active;  // a gas particle is active
  std::vector<char> near;        // gas active here or in a cell of the interaction list
  // ... and what the time-integration anchors do, which modules may extend:
  std::vector<char> drift, kick2, limiter;

  bool kicks_close() const { return kind == PassKind::step || kind == PassKind::final_step; }
  bool steps_open() const { return kind == PassKind::step || kind == PassKind::init; }
  bool is_active(const ParticleData& p, std::size_t i) const {
    return all_active || p.ti_end()[i] == now;
  }
};

// What tasks report during a pass; reset before each run of the graph.
class PassControl {
 public:
  void reset() {
    invalid_.store(false);
    moved_.store(false);
    std::lock_guard<std::mutex> lock(mutex_);
    failure_.clear();
  }
  // The interaction lists do not hold: stop the pass, rebuild and run it again.
  // moved: because a particle moved past its margin (found by every drift, so
  // deterministic); otherwise an H outgrew its cell's limit.
  void invalidate(bool moved) {
    if (moved) moved_.store(true);
    invalid_.store(true);
  }
  bool invalid() const { return invalid_.load(std::memory_order_relaxed); }
  bool moved() const { return moved_.load(); }
  // The first failure of a particle (a RunError thrown once the pass is over).
  void fail(const std::string& message) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (failure_.empty()) failure_ = message;
  }
  std::string take_failure() {
    std::lock_guard<std::mutex> lock(mutex_);
    std::string m;
    m.swap(failure_);
    return m;
  }

 private:
  std::atomic<bool> invalid_{false};
  std::atomic<bool> moved_{false};
  std::mutex mutex_;
  std::string failure_;
};

// Interactions counted by the neighbour loops, per thread (cost report).
struct alignas(64) ThreadCounts {
  LoopCounts value;
};

}  // namespace sphs
