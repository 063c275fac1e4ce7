// Asynchronous tasks: a body that starts work which ends later, outside the body (an MPI
// request tested with MPI_Test, a file written by another thread), returns a pending
// Completion; the task's successors are released when that work ends, and no thread waits for
// it meanwhile (see scheduler.hpp, "Asynchronous tasks").
//
// Why the body returns a Completion rather than receiving a handle: the engine's body is one
// switch over task types, so a normal case returns {} and an asynchronous case returns
// Completion::polled(test) or Completion::signalled(handle); the body's return type tells at
// compile time whether it can defer at all, so bodies returning void keep the scheduler's code
// path exactly as it was, and no task carries a handle it does not use.
#pragma once

#include <exception>
#include <memory>
#include <type_traits>
#include <utility>

namespace sphs {

class CompletionHandle;

namespace completion_detail {

struct SignalState;
struct Wakeup;

// One pending task's event, as the scheduler keeps it (one heap object per asynchronous task
// whose work did not end inside its body).
class Event {
 public:
  virtual ~Event() = default;
  // True once the work has ended. Throws the work's error if it ended with one; the event then
  // counts as ended and the run is cancelled with that exception.
  virtual bool test() = 0;
  // The run is cancelled while this event is pending: ask the work to end early. Called at most
  // once; test() is still called until it returns true (the run waits for every event).
  virtual void cancel() = 0;
  // Events that must be tested to notice their end (false: the end wakes the scheduler).
  virtual bool polled() const { return true; }
  // Signalled events remember whom to wake when they end; called once before the first test().
  virtual void watch(const std::shared_ptr<Wakeup>&) {}
};

struct NoCancel {
  void operator()() const noexcept {}
};

template <class Poll, class Cancel>
class PolledEvent final : public Event {
 public:
  PolledEvent(Poll poll, Cancel cancel) : poll_(std::move(poll)), cancel_(std::move(cancel)) {}
  bool test() override { return static_cast<bool>(poll_()); }
  void cancel() override { cancel_(); }

 private:
  Poll poll_;
  [[no_unique_address]] Cancel cancel_;
};

}  // namespace completion_detail

// What an asynchronous task's body returns. A default-constructed Completion is "done": the task
// completed when its body returned, as a normal task does.
class [[nodiscard]] Completion {
 public:
  Completion() noexcept = default;
  Completion(Completion&&) noexcept = default;
  Completion& operator=(Completion&&) noexcept = default;
  ~Completion() = default;

  // The work ends when poll() (bool(), e.g. a wrapped MPI_Test) returns true. The scheduler
  // calls poll from one thread at a time (any thread of the run, never two polls of the run at
  // once, so MPI_THREAD_SERIALIZED suffices for the polls themselves), between tasks and while
  // the run has nothing else to do, until it returns true; never again after that.
  // If poll throws, the event counts as ended and the run is cancelled with that exception.
  template <class Poll>
  static Completion polled(Poll poll) {
    return polled(std::move(poll), completion_detail::NoCancel{});
  }
  // As above; if the run is cancelled (an exception elsewhere) while the event is pending,
  // cancel() is called once (e.g. MPI_Cancel on the request), under the same one-at-a-time rule,
  // and poll is still called until it returns true. Exceptions from cancel are dropped: the run
  // already has an exception to report.
  template <class Poll, class Cancel>
  static Completion polled(Poll poll, Cancel cancel) {
    static_assert(std::is_invocable_r_v<bool, Poll&>, "poll must be callable as bool()");
    static_assert(std::is_invocable_v<Cancel&>, "cancel must be callable as void()");
    Completion c;
    c.event_ = std::make_unique<completion_detail::PolledEvent<Poll, Cancel>>(std::move(poll),
                                                                              std::move(cancel));
    return c;
  }
  // The work ends when some thread calls handle.complete(). Done already if it was called
  // without an error before.
  static Completion signalled(const CompletionHandle& handle);

  bool pending() const noexcept { return event_ != nullptr; }

 private:
  friend class Scheduler;
  std::unique_ptr<completion_detail::Event> event_;
};

// The signalling side of Completion::signalled: copies share one event. Thread-safe; meant to
// be handed to the thread that does the work (e.g. a file writer).
class CompletionHandle {
 public:
  CompletionHandle();  // a new event, not completed

  // Ends the event: the task's successors may start. Everything this thread did before the call
  // happens before them. The first call counts (with or without an error); later ones do
  // nothing. Must be called even after cancel_requested(): the run waits for it.
  void complete() const;
  // Ends the event with an error: the run is cancelled and `error` is re-thrown from run(), as
  // if the task's body had thrown it.
  void complete(std::exception_ptr error) const;

  bool completed() const;
  // The run was cancelled while this event was pending: the work may stop early (it must still
  // call complete()).
  bool cancel_requested() const;

 private:
  friend class Completion;
  std::shared_ptr<completion_detail::SignalState> state_;
};

}  // namespace sphs
