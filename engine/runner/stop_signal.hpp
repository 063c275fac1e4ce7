// SIGINT and SIGTERM during `sphs run`: the handler only records the signal
// (nothing else is async-signal-safe); the run loop looks between steps,
// writes a checkpoint and exits with exit_checkpointed (commands.hpp). The
// handler is installed with SA_RESETHAND, so a second signal of the same kind
// has its default effect at once, for a user who does not want to wait for the
// end of the step and the checkpoint.
#pragma once

namespace sphs {

class StopSignals {
 public:
  StopSignals();   // installs the handlers for SIGINT and SIGTERM
  ~StopSignals();  // restores the previous ones
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

  // 0, or the first signal received since construction.
  static int received();
  static const char* name(int signal);  // "SIGINT", "SIGTERM"
};

}  // namespace sphs
