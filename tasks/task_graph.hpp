// A dependency graph of tasks: the unit of work that the scheduler runs.
//
// The graph knows nothing of SPH. A task is a small integer type (drift, self, pair, ghost ...,
// named by the user of the library through a TaskNames table), a subtype (density, gradient,
// force, or none), one or two opaque cell ids, a cost estimate, a skip flag, an opaque payload
// and a list of successors. An edge a -> b means "b may start only after a has finished".
//
// Life cycle (SWIFT's engine_maketasks / scheduler_ranktasks / scheduler_reweight; Schaller et
// al. 2016, PASC'16; Gonnet et al. 2016, arXiv:1601.05384): build once per rebuild with
// add_task / add_dependency, then finalize(), which stores the edges compactly, checks that the
// graph is acyclic (a topological sort that names the tasks of a cycle if it fails) and computes
// the critical-path weight of every task (own cost + the largest weight among its successors)
// that the scheduler uses as priority. Each step the graph is "activated": the engine sets the
// skip flags of the tasks whose cells hold no active particles. Counters need no explicit reset
// (see scheduler.hpp).
//
// Skipped tasks are pass-through: they complete at once without running the body, but order is
// still transitive through them (a -> s -> b with s skipped still runs a before b). This makes
// skipping safe whatever the engine skips, at the price of touching the skipped tasks' edges
// once per step (a few ns per edge, no spawn).
#pragma once

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace sphs {

using TaskId = std::int32_t;

// A malformed graph: a cycle, an edge to an unknown task, a type outside the name table.
// A programming error of the graph's builder, not of the user's input.
class TaskGraphError : public std::logic_error {
 public:
  explicit TaskGraphError(const std::string& message) : std::logic_error(message) {}
};

// Names of the task types and subtypes, indexed by the user's enums. By convention subtype 0
// is the empty name "" (no subtype), as in the profile CSV of conventions.md.
// Per-type flags let each module that registers types say how the scheduler treats them:
// `asynchronous` types may return a pending Completion from their body (completion.hpp);
// the scheduler rejects one from any other type (a body that forgot to wait is a bug).
struct TaskNames {
  static constexpr std::uint8_t asynchronous = 1;

  std::vector<std::string> types;
  std::vector<std::string> subtypes{""};
  std::vector<std::uint8_t> type_flags{};  // per type; types past its end have no flags

  std::string_view type(int t) const;     // "?" when out of range
  std::string_view subtype(int s) const;  // "?" when out of range
  std::uint8_t flags(int t) const;        // 0 when out of range
  bool is_asynchronous(int t) const { return (flags(t) & asynchronous) != 0; }
  // Appends a type (e.g. a module registering its own); returns its index.
  int add_type(std::string name, std::uint8_t flag_bits = 0);
};

// One task as the body sees it. Kept small (48 bytes) because the scheduler reads it once per
// execution and the graph may hold 10^5 of them.
struct Task {
  TaskId id = -1;
  std::int16_t type = 0;
  std::int16_t subtype = 0;
  std::int32_t ci = -1;      // opaque cell id
  std::int32_t cj = -1;      // second cell of a pair task, -1 for one-cell tasks
  bool skip = false;         // set by activation; a skipped task completes without its body
  double cost = 1.0;         // estimate (any unit, e.g. ns or pair interactions); >= 0
  double priority = 0.0;     // critical-path weight, set by finalize()
  std::int64_t payload = 0;  // opaque to the scheduler (e.g. an index into engine data)
};

class TaskGraph {
 public:
  explicit TaskGraph(TaskNames names = {});
  TaskGraph(TaskGraph&&) noexcept;
  TaskGraph& operator=(TaskGraph&&) noexcept;
  ~TaskGraph();

  // --- building ---------------------------------------------------------------------------
  // Returns the new task's id (ids are dense: 0, 1, 2, ...). Throws TaskGraphError if type or
  // subtype is outside the name table or cost is negative / not finite.
  TaskId add_task(int type, int subtype, std::int32_t ci, std::int32_t cj = -1, double cost = 1.0,
                  std::int64_t payload = 0);
  // Edge a -> b. Duplicated edges are allowed (and counted twice: harmless). Invalidates
  // finalize(); call it again before running.
  void add_dependency(TaskId a, TaskId b);
  // Compacts the edges, checks for cycles (throws TaskGraphError naming the tasks of one cycle),
  // computes priorities and resets the dependency counters.
  void finalize();
  void clear();  // empty graph, same names
  void reserve(std::size_t tasks, std::size_t edges);

  // --- activation (between runs only) ------------------------------------------------------
  void set_skip(TaskId t, bool skip) { tasks_[static_cast<std::size_t>(t)].skip = skip; }
  void set_all_skipped(bool skip);
  // skip = !is_active(task) for every task; is_active is bool(const Task&).
  template <class IsActive>
  void activate(IsActive&& is_active) {
    for (Task& t : tasks_) t.skip = !is_active(static_cast<const Task&>(t));
  }
  // Costs may be updated between runs (e.g. from measured times); call update_priorities() after.
  void set_cost(TaskId t, double cost);
  void update_priorities();

  // --- inspection ---------------------------------------------------------------------------
  std::size_t size() const { return tasks_.size(); }
  std::size_t edge_count() const;
  bool finalized() const { return finalized_; }
  const Task& task(TaskId t) const { return tasks_[static_cast<std::size_t>(t)]; }
  std::span<const Task> tasks() const { return tasks_; }
  std::span<const TaskId> successors(TaskId t) const;  // finalized graphs only
  std::int32_t in_degree(TaskId t) const { return in_degree_[static_cast<std::size_t>(t)]; }
  std::span<const TaskId> roots() const {
    return roots_;
  }  // in-degree 0, by priority, highest first
  const TaskNames& names() const { return names_; }
  // Length of the longest chain of costs (the critical path; the bound on any parallel run).
  double critical_path() const { return critical_path_; }
  double total_cost() const;
  std::size_t skipped_count() const;
  // "pair/density(3,7) #12": for error messages and logs.
  std::string describe(TaskId t) const;
  // Task ids in one topological order (valid after finalize()).
  std::span<const TaskId> topological_order() const { return order_; }

 private:
  friend class Scheduler;
  void reset_counters();  // wait[t] = in_degree[t] for all t
  [[noreturn]] void report_cycle(const std::vector<std::int32_t>& remaining_in_degree) const;

  TaskNames names_;
  std::vector<Task> tasks_;
  std::vector<std::pair<TaskId, TaskId>> edges_;  // as added; compacted by finalize()
  // Compressed successor lists: successors of t are succ_[succ_begin_[t] .. succ_begin_[t+1]).
  std::vector<std::int32_t> succ_begin_;
  std::vector<TaskId> succ_;
  std::vector<std::int32_t> in_degree_;
  std::vector<TaskId> roots_;
  std::vector<TaskId> order_;
  // Live dependency counters used by the scheduler (one per task).
  std::unique_ptr<std::atomic<std::int32_t>[]> wait_;
  bool counters_dirty_ = true;
  bool finalized_ = false;
  double critical_path_ = 0.0;
};

// Dumps the graph for replay_profile.py / plotting: `path` gets the task table
//   task,type,subtype,ci,cj,cost,priority,skip
// and edges_path(path) (same name with "_edges" before the extension) gets one row per edge
//   from,to
// Throws TaskGraphError if the graph is not finalized, std::runtime_error if a file cannot be
// written.
void write_graph_csv(const TaskGraph& graph, const std::filesystem::path& path);
std::filesystem::path edges_path(const std::filesystem::path& graph_csv);

}  // namespace sphs
