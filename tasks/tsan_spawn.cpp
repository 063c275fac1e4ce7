// ThreadSanitizer builds only (tasks/CMakeLists.txt), compiled WITHOUT -fsanitize=thread: the
// TBB task object is constructed, run and recycled here, where TSan does not look, because the
// synchronisation protecting it lives in the uninstrumented libtbb. What the task does, fn(arg),
// is instrumented again; see scheduler.hpp (scheduler_detail::spawn) for the annotations.
#include <oneapi/tbb/task_group.h>

namespace sphs::scheduler_detail {

void run_uninstrumented(tbb::task_group& group, void (*fn)(void*), void* arg) {
  group.run([fn, arg] { fn(arg); });
}

}  // namespace sphs::scheduler_detail
