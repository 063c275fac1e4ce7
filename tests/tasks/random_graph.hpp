// Random DAGs for the scheduler tests: edges go from lower to higher rank of a random
// permutation, so the ids carry no hint of the order.
#pragma once

#include <algorithm>
#include <numeric>
#include <random>
#include <utility>
#include <vector>

#include "task_graph.hpp"

namespace sphs::test {

enum TestType : int { kWork = 0, kOther = 1 };

inline TaskNames test_names() {
  return TaskNames{{"work", "other"}, {"", "density", "force"}};
}

// The same names with "other" marked asynchronous (its bodies may return a pending Completion).
inline TaskNames async_test_names() {
  TaskNames names = test_names();
  names.type_flags = {0, TaskNames::asynchronous};
  return names;
}

// n tasks, each with up to max_predecessors random predecessors of lower rank.
inline TaskGraph random_dag(int n, int max_predecessors, unsigned seed,
                            std::vector<std::pair<TaskId, TaskId>>* edges = nullptr,
                            TaskNames names = test_names()) {
  std::mt19937 rng(seed);
  TaskGraph g(std::move(names));
  std::uniform_real_distribution<double> cost(0.5, 2.0);
  for (int i = 0; i < n; ++i)
    g.add_task(static_cast<int>(rng() % 2), static_cast<int>(rng() % 3), i,
               (i % 3 == 0) ? -1 : i + 1, cost(rng));
  std::vector<TaskId> rank_to_id(static_cast<std::size_t>(n));
  std::iota(rank_to_id.begin(), rank_to_id.end(), 0);
  std::shuffle(rank_to_id.begin(), rank_to_id.end(), rng);
  for (int r = 1; r < n; ++r) {
    const int k = static_cast<int>(rng() % static_cast<unsigned>(max_predecessors + 1));
    for (int e = 0; e < k; ++e) {
      const int pr = static_cast<int>(rng() % static_cast<unsigned>(r));
      g.add_dependency(rank_to_id[static_cast<std::size_t>(pr)],
                       rank_to_id[static_cast<std::size_t>(r)]);
      if (edges)
        edges->emplace_back(rank_to_id[static_cast<std::size_t>(pr)],
                            rank_to_id[static_cast<std::size_t>(r)]);
    }
  }
  g.finalize();
  return g;
}

}  // namespace sphs::test
