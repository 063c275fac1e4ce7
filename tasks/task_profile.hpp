// What the scheduler measured: per-task records (the profile CSV of conventions.md) and per-run
// statistics (time per task type, time outside task bodies, idle time per thread).
//
// All times come from std::chrono::steady_clock, one clock shared by all threads. Profile times
// are nanoseconds since the profile's epoch (its construction, or reset_epoch()), so that the
// runs of successive steps line up on one time axis and the gaps between them (engine work
// outside the task graph) stay visible in the timeline plot.
#pragma once

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <iosfwd>
#include <string>
#include <vector>

#include "task_graph.hpp"

namespace sphs {

using SteadyClock = std::chrono::steady_clock;

inline std::int64_t steady_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(SteadyClock::now().time_since_epoch())
      .count();
}

// One executed task (skipped tasks leave no record).
struct TaskRecord {
  std::int64_t step;
  std::int64_t start_ns;  // relative to the profile's epoch
  std::int64_t end_ns;
  std::int32_t ci;
  std::int32_t cj;
  std::int16_t type;
  std::int16_t subtype;
  std::int32_t thread;
  TaskId task;       // id in the graph that was run (not written to the CSV)
  std::int32_t run;  // index of the Scheduler::run() call on this profile (not in the CSV)
};

// An asynchronous task whose body returned a pending Completion (completion.hpp): its
// TaskRecord's end_ns is when the body returned, this is when the scheduler saw the event end.
struct CompletionRecord {
  std::int64_t step;
  std::int64_t body_end_ns;  // = the TaskRecord's end_ns
  std::int64_t end_ns;       // relative to the profile's epoch, like the TaskRecord's times
  TaskId task;
  std::int32_t run;
};

// Per-thread record buffers, filled without locks (each thread writes only its own vector).
class TaskProfile {
 public:
  TaskProfile();
  void reset_epoch();
  std::int64_t epoch_ns() const { return epoch_ns_; }
  // Rows recorded by later runs carry this step number.
  void set_step(std::int64_t step) { step_ = step; }
  std::int64_t step() const { return step_; }
  // Number of Scheduler::run() calls that recorded into this profile so far.
  std::int32_t runs() const { return runs_; }

  std::size_t size() const;  // number of records over all threads
  // All records, sorted by (step, start_ns, thread).
  std::vector<TaskRecord> records() const;
  void clear();  // drops the records (and completion records), keeps the epoch
  // One per asynchronous task that did not complete in its body, in the order they ended (not
  // written to the CSV, whose format is fixed).
  const std::vector<CompletionRecord>& completions() const { return completions_; }

  // CSV with the header `step,type,subtype,ci,cj,thread,start_ns,end_ns`, one row per record.
  void write_csv(std::ostream& out, const TaskNames& names, bool header = true) const;
  // Appends the records to `path` (writing the header if the file is new or empty), then
  // clear(). Throws std::runtime_error if the file cannot be written.
  void append_csv(const std::filesystem::path& path, const TaskNames& names);

  static constexpr const char* csv_header = "step,type,subtype,ci,cj,thread,start_ns,end_ns";

 private:
  friend class Scheduler;
  std::vector<TaskRecord>& thread_buffer(int thread) {
    return per_thread_[static_cast<std::size_t>(thread)];
  }
  void ensure_threads(int threads);

  std::vector<std::vector<TaskRecord>> per_thread_;
  std::vector<CompletionRecord> completions_;  // appended by Scheduler::run after the join
  std::int64_t epoch_ns_ = 0;
  std::int64_t step_ = 0;
  std::int32_t runs_ = 0;
};

struct TaskTypeStatistics {
  std::int64_t count = 0;     // executed tasks
  std::int64_t total_ns = 0;  // summed body time
  // Asynchronous tasks whose body returned a pending Completion, and their summed time from the
  // body's return to the end of the event being seen (time no thread spent on them).
  std::int64_t pending = 0;
  std::int64_t pending_ns = 0;
};

// Statistics of one run (or, after merge(), of several).
struct RunStatistics {
  int threads = 0;
  int type_count = 0;     // size of the name table's type list
  int subtype_count = 0;  // size of the name table's subtype list
  std::int64_t runs = 0;
  std::int64_t wall_ns = 0;   // run() entry to exit (summed over runs after merge)
  std::int64_t executed = 0;  // task bodies called
  std::int64_t skipped = 0;   // tasks completed without their body
  // Per thread: time in task bodies, time in the scheduler around them (counter updates,
  // spawns, skipped-task propagation, profiling, testing pending events between tasks), and the
  // rest of wall_ns (waiting for work or for pending events).
  std::vector<std::int64_t> busy_ns, overhead_ns, idle_ns;
  // Outside the parallel region: arena entry, counter reset, root spawning, final wait.
  std::int64_t setup_ns = 0;
  // Indexed by type * subtype_count + subtype.
  std::vector<TaskTypeStatistics> by_kind;

  const TaskTypeStatistics& of(int type, int subtype) const {
    return by_kind[static_cast<std::size_t>(type * subtype_count + subtype)];
  }
  TaskTypeStatistics of_type(int type) const;  // summed over subtypes
  std::int64_t total_busy_ns() const;
  std::int64_t total_overhead_ns() const;  // the scheduler's time outside task bodies
  std::int64_t total_idle_ns() const;
  // Average scheduler time per executed task (overhead / executed), ns.
  double overhead_per_task_ns() const;
  void merge(const RunStatistics& other);
  // Human-readable table: per type/subtype count, total and mean time; per thread busy,
  // overhead, idle.
  std::string summary(const TaskNames& names) const;
};

}  // namespace sphs
