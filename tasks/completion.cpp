#include "completion.hpp"

#include "pending_events.hpp"

namespace sphs {

namespace completion_detail {
namespace {

// The scheduler's view of a CompletionHandle: ended when the state says so; wakes the
// scheduler through the Wakeup it was given by watch().
class SignalEvent final : public Event {
 public:
  explicit SignalEvent(std::shared_ptr<SignalState> state) : state_(std::move(state)) {}

  bool test() override {
    if (state_->state.load(std::memory_order_acquire) != SignalState::ended) return false;
    if (state_->error) std::rethrow_exception(state_->error);
    return true;
  }
  void cancel() override { state_->cancel_requested.store(true, std::memory_order_release); }
  // Only the first event watching a state is woken; one that shares a handle already watched
  // (or completing) is tested with the back-off of polled events instead.
  bool polled() const override { return !watched_; }
  void watch(const std::shared_ptr<Wakeup>& wakeup) override {
    if (state_->claimed.exchange(true, std::memory_order_acq_rel)) return;
    state_->wakeup = wakeup;
    int expected = SignalState::open;
    watched_ = state_->state.compare_exchange_strong(expected, SignalState::watched,
                                                     std::memory_order_acq_rel);
  }

 private:
  std::shared_ptr<SignalState> state_;
  bool watched_ = false;
};

void complete_state(SignalState& s, std::exception_ptr error) {
  int seen = s.state.load(std::memory_order_acquire);
  do {
    if (seen == SignalState::ending || seen == SignalState::ended) return;  // not the first call
  } while (!s.state.compare_exchange_weak(seen, SignalState::ending, std::memory_order_acq_rel,
                                          std::memory_order_acquire));
  s.error = std::move(error);
  s.state.store(SignalState::ended, std::memory_order_release);
  // `seen == watched`: a run is waiting for this event. The Wakeup is shared, so it outlives the
  // run even if the run sees `ended` and returns before this call does.
  if (seen == SignalState::watched) s.wakeup->notify();
}

}  // namespace
}  // namespace completion_detail

Completion Completion::signalled(const CompletionHandle& handle) {
  const auto& s = *handle.state_;
  if (s.state.load(std::memory_order_acquire) == completion_detail::SignalState::ended && !s.error)
    return {};
  Completion c;
  c.event_ = std::make_unique<completion_detail::SignalEvent>(handle.state_);
  return c;
}

CompletionHandle::CompletionHandle() : state_(std::make_shared<completion_detail::SignalState>()) {}

void CompletionHandle::complete() const {
  completion_detail::complete_state(*state_, nullptr);
}

void CompletionHandle::complete(std::exception_ptr error) const {
  completion_detail::complete_state(*state_, std::move(error));
}

bool CompletionHandle::completed() const {
  return state_->state.load(std::memory_order_acquire) == completion_detail::SignalState::ended;
}

bool CompletionHandle::cancel_requested() const {
  return state_->cancel_requested.load(std::memory_order_acquire);
}

}  // namespace sphs
