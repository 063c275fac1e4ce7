// ThreadSanitizer builds only (tests/tasks/CMakeLists.txt): proves that the TSan run still
// sees races in task bodies after the TBB hand-off annotations of tasks/scheduler.hpp.
// Without arguments, 8 independent tasks add to one int: a real data race, the test expects
// TSan to fail the process. With "ordered", the same tasks form a dependency chain: no race.
#include <chrono>
#include <cstdio>
#include <cstring>
#include <thread>

#include "scheduler.hpp"
#include "task_graph.hpp"

int main(int argc, char** argv) {
  const bool ordered = argc > 1 && std::strcmp(argv[1], "ordered") == 0;
  sphs::TaskGraph graph(sphs::TaskNames{{"add"}});
  constexpr int n = 8;
  for (int i = 0; i < n; ++i) graph.add_task(0, 0, i, -1, 1.0, i);
  if (ordered)
    for (int i = 0; i + 1 < n; ++i) graph.add_dependency(i, i + 1);
  graph.finalize();
  int sum = 0;
  sphs::Scheduler scheduler(2);
  scheduler.run(graph, [&sum](const sphs::Task& t, int) {
    // Long enough that both threads take tasks.
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    sum += static_cast<int>(t.payload);
  });
  std::printf("sum %d\n", sum);
  return sum == n * (n - 1) / 2 ? 0 : 1;
}
