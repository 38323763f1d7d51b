#pragma once
// SIGINT/SIGTERM during a run (README § Outputs, overwriting, signals and exit codes).
//
// While an InterruptScope lives, the first SIGINT or SIGTERM is recorded instead of ending the
// process (the handlers reset themselves, so a second signal ends it at once, as usual). The
// closed loop polls pending_interrupt() after every planning step: the current step is finished,
// the run ends with outcome "interrupted" (status.json "interrupted", summary.json of the steps
// done) and `crossplan run` exits 128 + the signal (130 for SIGINT, 143 for SIGTERM). A signal
// before the run has started throws Interrupted (nothing is written). Without a scope,
// pending_interrupt() is always 0 and signals keep their default action.

#include <string>

#include "crossplan/core/error.hpp"

namespace crossplan::sim {

class InterruptScope {
 public:
  InterruptScope();   // installs the handlers; clears any recorded signal
  ~InterruptScope();  // restores the previous handlers
  InterruptScope(const InterruptScope&) = delete;
  InterruptScope& operator=(const InterruptScope&) = delete;
};

// The recorded signal number (SIGINT, SIGTERM), or 0.
int pending_interrupt();

// "SIGINT", "SIGTERM", or "signal N".
std::string signal_name(int signal);

// A run stopped by a signal before it had started: no output was written.
class Interrupted : public core::Error {
 public:
  explicit Interrupted(int signal);
  int signal() const { return signal_; }

 private:
  int signal_;
};

}  // namespace crossplan::sim
