// The task types of a run, registered by its modules (module.hpp): each module
// adds the types it owns at start-up, the driver turns the table into the graph's
// TaskNames and dispatches every task to the module that owns its type. Adding a
// module's tasks therefore edits neither the scheduler nor the driver.
#pragma once

#include <algorithm>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "task_graph.hpp"

namespace sphs {

class Module;

class TaskTypes {
 public:
  // A new type owned by `owner`; its id. Names are unique.
  int add_type(const std::string& name, Module* owner) {
    if (find(names_.types, name) >= 0)
      throw std::logic_error("task type registered twice: " + name);
    names_.types.push_back(name);
    owners_.push_back(owner);
    return static_cast<int>(names_.types.size()) - 1;
  }
  // The id of subtype `name` (shared by every module that uses it), created on first
  // use; subtype 0 is "" (none).
  int subtype(const std::string& name) {
    const int k = find(names_.subtypes, name);
    if (k >= 0) return k;
    names_.subtypes.push_back(name);
    return static_cast<int>(names_.subtypes.size()) - 1;
  }
  // The `sphs check` plan line lists tasks in step order: `name` at position `order`.
  void plan(const std::string& name, double order) { plan_.emplace_back(order, name); }

  const TaskNames& names() const { return names_; }
  Module* owner(int type) const { return owners_[static_cast<std::size_t>(type)]; }
  std::vector<std::string> plan_line() const {
    std::vector<std::pair<double, std::string>> p = plan_;
    std::stable_sort(p.begin(), p.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    std::vector<std::string> out;
    for (const auto& e : p) out.push_back(e.second);
    return out;
  }

 private:
  static int find(const std::vector<std::string>& v, const std::string& name) {
    for (std::size_t k = 0; k < v.size(); ++k)
      if (v[k] == name) return static_cast<int>(k);
    return -1;
  }
  TaskNames names_{{}, {""}};
  std::vector<Module*> owners_;
  std::vector<std::pair<double, std::string>> plan_;
};

}  // namespace sphs
