#pragma once
/// \file Clean interruption of a run: SIGINT (Ctrl-C) and SIGTERM are caught while a guard lives, and
/// the run loop asks interrupt_signal() after each step, ending at that step with its output whole
/// (exit status 128 + the signal: 130, 143). A second signal while the first is handled ends the
/// process at once, as without the guard.
#include <csignal>

namespace fowt::apps {

class InterruptGuard {
 public:
  InterruptGuard();   ///< installs the handlers (and clears an earlier signal)
  ~InterruptGuard();  ///< restores the handlers there were
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;

 private:
  struct sigaction old_int_{}, old_term_{};
};

/// The signal caught since the guard was made (SIGINT, SIGTERM), or 0.
int interrupt_signal();

/// "SIGINT", "SIGTERM", or "signal N".
const char* signal_name(int sig);

}  // namespace fowt::apps
