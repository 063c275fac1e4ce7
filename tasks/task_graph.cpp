#include "task_graph.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

namespace sphs {

std::string_view TaskNames::type(int t) const {
  if (t < 0 || static_cast<std::size_t>(t) >= types.size()) return "?";
  return types[static_cast<std::size_t>(t)];
}

std::string_view TaskNames::subtype(int s) const {
  if (s < 0 || static_cast<std::size_t>(s) >= subtypes.size()) return "?";
  return subtypes[static_cast<std::size_t>(s)];
}

std::uint8_t TaskNames::flags(int t) const {
  if (t < 0 || static_cast<std::size_t>(t) >= type_flags.size()) return 0;
  return type_flags[static_cast<std::size_t>(t)];
}

int TaskNames::add_type(std::string name, std::uint8_t flag_bits) {
  types.push_back(std::move(name));
  if (flag_bits != 0 || !type_flags.empty()) {
    type_flags.resize(types.size(), 0);
    type_flags.back() = flag_bits;
  }
  return static_cast<int>(types.size()) - 1;
}

TaskGraph::TaskGraph(TaskNames names) : names_(std::move(names)) {
  if (names_.subtypes.empty()) names_.subtypes.emplace_back("");
}
TaskGraph::TaskGraph(TaskGraph&&) noexcept = default;
TaskGraph& TaskGraph::operator=(TaskGraph&&) noexcept = default;
TaskGraph::~TaskGraph() = default;

TaskId TaskGraph::add_task(int type, int subtype, std::int32_t ci, std::int32_t cj, double cost,
                           std::int64_t payload) {
  if (type < 0 || static_cast<std::size_t>(type) >= names_.types.size())
    throw TaskGraphError("add_task: type " + std::to_string(type) + " is not in the name table (" +
                         std::to_string(names_.types.size()) + " types)");
  if (subtype < 0 || static_cast<std::size_t>(subtype) >= names_.subtypes.size())
    throw TaskGraphError("add_task: subtype " + std::to_string(subtype) +
                         " is not in the name table (" + std::to_string(names_.subtypes.size()) +
                         " subtypes)");
  if (!(cost >= 0.0) || !std::isfinite(cost))
    throw TaskGraphError("add_task: cost must be finite and >= 0, got " + std::to_string(cost));
  if (tasks_.size() >= static_cast<std::size_t>(INT32_MAX))
    throw TaskGraphError("add_task: too many tasks");
  Task t;
  t.id = static_cast<TaskId>(tasks_.size());
  t.type = static_cast<std::int16_t>(type);
  t.subtype = static_cast<std::int16_t>(subtype);
  t.ci = ci;
  t.cj = cj;
  t.cost = cost;
  t.payload = payload;
  tasks_.push_back(t);
  finalized_ = false;
  return t.id;
}

void TaskGraph::add_dependency(TaskId a, TaskId b) {
  const auto n = static_cast<TaskId>(tasks_.size());
  if (a < 0 || a >= n || b < 0 || b >= n)
    throw TaskGraphError("add_dependency: unknown task in edge " + std::to_string(a) + " -> " +
                         std::to_string(b) + " (graph has " + std::to_string(n) + " tasks)");
  if (a == b) throw TaskGraphError("add_dependency: task depends on itself: " + describe(a));
  edges_.emplace_back(a, b);
  finalized_ = false;
}

void TaskGraph::reserve(std::size_t tasks, std::size_t edges) {
  tasks_.reserve(tasks);
  edges_.reserve(edges);
}

void TaskGraph::clear() {
  tasks_.clear();
  edges_.clear();
  succ_begin_.clear();
  succ_.clear();
  in_degree_.clear();
  roots_.clear();
  order_.clear();
  wait_.reset();
  counters_dirty_ = true;
  finalized_ = false;
  critical_path_ = 0.0;
}

void TaskGraph::finalize() {
  const std::size_t n = tasks_.size();
  // Compressed successor lists (counting sort of the edges by source), keeping the order in
  // which the edges were added so that runs are reproducible.
  succ_begin_.assign(n + 1, 0);
  in_degree_.assign(n, 0);
  for (const auto& [a, b] : edges_) {
    ++succ_begin_[static_cast<std::size_t>(a) + 1];
    ++in_degree_[static_cast<std::size_t>(b)];
  }
  for (std::size_t i = 0; i < n; ++i) succ_begin_[i + 1] += succ_begin_[i];
  succ_.assign(edges_.size(), 0);
  {
    std::vector<std::int32_t> fill(succ_begin_.begin(), succ_begin_.end() - 1);
    for (const auto& [a, b] : edges_) succ_[static_cast<std::size_t>(fill[a]++)] = b;
  }

  // Kahn's topological sort; whatever is left with a non-zero count lies on or behind a cycle.
  std::vector<std::int32_t> remaining(in_degree_);
  order_.clear();
  order_.reserve(n);
  for (std::size_t i = 0; i < n; ++i)
    if (remaining[i] == 0) order_.push_back(static_cast<TaskId>(i));
  for (std::size_t head = 0; head < order_.size(); ++head) {
    for (TaskId s : successors(order_[head]))
      if (--remaining[static_cast<std::size_t>(s)] == 0) order_.push_back(s);
  }
  if (order_.size() != n) report_cycle(remaining);

  wait_ = std::make_unique<std::atomic<std::int32_t>[]>(n);
  finalized_ = true;  // successors() is usable from here on
  update_priorities();
  reset_counters();
}

void TaskGraph::update_priorities() {
  if (!finalized_) throw TaskGraphError("update_priorities: graph is not finalized");
  // Reverse topological order: weight = own cost + max over successors (SWIFT's
  // scheduler_reweight, Schaller et al. 2024, uses the sum; the max is the true critical-path
  // length and does not overflow on wide graphs).
  critical_path_ = 0.0;
  for (auto it = order_.rbegin(); it != order_.rend(); ++it) {
    Task& t = tasks_[static_cast<std::size_t>(*it)];
    double longest = 0.0;
    for (TaskId s : successors(t.id))
      longest = std::max(longest, tasks_[static_cast<std::size_t>(s)].priority);
    t.priority = t.cost + longest;
    critical_path_ = std::max(critical_path_, t.priority);
  }
  roots_.clear();
  for (std::size_t i = 0; i < tasks_.size(); ++i)
    if (in_degree_[i] == 0) roots_.push_back(static_cast<TaskId>(i));
  std::stable_sort(roots_.begin(), roots_.end(), [&](TaskId a, TaskId b) {
    return tasks_[static_cast<std::size_t>(a)].priority >
           tasks_[static_cast<std::size_t>(b)].priority;
  });
}

void TaskGraph::set_cost(TaskId t, double cost) {
  if (!(cost >= 0.0) || !std::isfinite(cost))
    throw TaskGraphError("set_cost: cost must be finite and >= 0, got " + std::to_string(cost));
  tasks_[static_cast<std::size_t>(t)].cost = cost;
}

void TaskGraph::set_all_skipped(bool skip) {
  for (Task& t : tasks_) t.skip = skip;
}

void TaskGraph::reset_counters() {
  for (std::size_t i = 0; i < tasks_.size(); ++i)
    wait_[i].store(in_degree_[i], std::memory_order_relaxed);
  counters_dirty_ = false;
}

std::size_t TaskGraph::edge_count() const {
  return edges_.size();
}

std::span<const TaskId> TaskGraph::successors(TaskId t) const {
  const auto i = static_cast<std::size_t>(t);
  return {succ_.data() + succ_begin_[i], succ_.data() + succ_begin_[i + 1]};
}

double TaskGraph::total_cost() const {
  double sum = 0.0;
  for (const Task& t : tasks_) sum += t.cost;
  return sum;
}

std::size_t TaskGraph::skipped_count() const {
  return static_cast<std::size_t>(
      std::count_if(tasks_.begin(), tasks_.end(), [](const Task& t) { return t.skip; }));
}

std::string TaskGraph::describe(TaskId id) const {
  if (id < 0 || static_cast<std::size_t>(id) >= tasks_.size())
    return std::string("#").append(std::to_string(id));
  const Task& t = tasks_[static_cast<std::size_t>(id)];
  std::string s(names_.type(t.type));
  if (!names_.subtype(t.subtype).empty()) {
    s += '/';
    s += names_.subtype(t.subtype);
  }
  s.append("(").append(std::to_string(t.ci));
  if (t.cj >= 0) s.append(",").append(std::to_string(t.cj));
  s.append(") #").append(std::to_string(t.id));
  return s;
}

void TaskGraph::report_cycle(const std::vector<std::int32_t>& remaining) const {
  // Every task left over by Kahn's sort has a left-over predecessor, so walking predecessors
  // from any of them must revisit a task: that closes a cycle.
  const std::size_t n = tasks_.size();
  std::vector<std::vector<TaskId>> predecessors(n);
  for (const auto& [a, b] : edges_)
    if (remaining[static_cast<std::size_t>(a)] > 0 && remaining[static_cast<std::size_t>(b)] > 0)
      predecessors[static_cast<std::size_t>(b)].push_back(a);
  TaskId start = -1;
  for (std::size_t i = 0; i < n && start < 0; ++i)
    if (remaining[i] > 0) start = static_cast<TaskId>(i);
  std::vector<std::int32_t> position(n, -1);
  std::vector<TaskId> walk;
  TaskId t = start;
  while (position[static_cast<std::size_t>(t)] < 0) {
    position[static_cast<std::size_t>(t)] = static_cast<std::int32_t>(walk.size());
    walk.push_back(t);
    t = predecessors[static_cast<std::size_t>(t)].front();
  }
  // walk[position[t]] ... walk.back() is the cycle, in reverse edge order.
  std::vector<TaskId> cycle(walk.begin() + position[static_cast<std::size_t>(t)], walk.end());
  std::reverse(cycle.begin(), cycle.end());
  std::ostringstream msg;
  msg << "task graph has a dependency cycle of " << cycle.size() << " tasks: ";
  for (TaskId c : cycle) msg << describe(c) << " -> ";
  msg << describe(cycle.front());
  const auto stuck =
      std::count_if(remaining.begin(), remaining.end(), [](auto r) { return r > 0; });
  msg << " (" << stuck << " tasks cannot start)";
  throw TaskGraphError(msg.str());
}

std::filesystem::path edges_path(const std::filesystem::path& graph_csv) {
  std::filesystem::path p = graph_csv;
  const std::string ext = p.has_extension() ? p.extension().string() : std::string(".csv");
  p.replace_filename(p.stem().string() + "_edges" + ext);
  return p;
}

void write_graph_csv(const TaskGraph& graph, const std::filesystem::path& path) {
  if (!graph.finalized()) throw TaskGraphError("write_graph_csv: graph is not finalized");
  std::ofstream tasks(path);
  if (!tasks) throw std::runtime_error("cannot write task graph file " + path.string());
  tasks.precision(12);
  tasks << "task,type,subtype,ci,cj,cost,priority,skip\n";
  for (const Task& t : graph.tasks())
    tasks << t.id << ',' << graph.names().type(t.type) << ',' << graph.names().subtype(t.subtype)
          << ',' << t.ci << ',' << t.cj << ',' << t.cost << ',' << t.priority << ','
          << (t.skip ? 1 : 0) << '\n';
  const auto epath = edges_path(path);
  std::ofstream edges(epath);
  if (!edges) throw std::runtime_error("cannot write task graph edge file " + epath.string());
  edges << "from,to\n";
  for (const Task& t : graph.tasks())
    for (TaskId s : graph.successors(t.id)) edges << t.id << ',' << s << '\n';
  if (!tasks || !edges) throw std::runtime_error("error while writing " + path.string());
}

}  // namespace sphs
