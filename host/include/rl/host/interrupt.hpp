// rl/host/interrupt.hpp — SIGINT and SIGTERM ask a run to stop at the next
// episode boundary, where it writes what it has (rlhost run: episodes.csv so
// far and summary.json with "status": "interrupted") and exits 128 + the
// signal's number (130 for SIGINT, 143 for SIGTERM).
#pragma once

#include <stdexcept>
#include <string>

namespace rl::host {

// Installs the handlers: the first SIGINT or SIGTERM is recorded and the
// handler set back to the default, so that a second one ends the process at
// once.
void install_interrupt_handlers();

// The signal received since the handlers were installed, or 0.
int interrupt_signal();

// Thrown by rl::host::Run (rl/host/run.hpp) at the episode boundary after a
// signal.
class Interrupted : public std::runtime_error {
 public:
  explicit Interrupted(int signal);
  int signal() const { return signal_; }
  int exit_status() const { return 128 + signal_; }

 private:
  int signal_;
};

}  // namespace rl::host
