#pragma once
// SIGINT and SIGTERM as a request to stop (docs/cli.md, "Interruption"): the handler only records
// the signal; each command looks at it at its next frame (simulate, render), while it waits for
// FFmpeg or gnuplot (encode, plot) and between the steps of `run`, finishes the file it is
// writing, and exits 128 + signal (130 for SIGINT, 143 for SIGTERM). A second signal ends the
// process at once with the default action.
#include <atomic>
#include <stdexcept>
#include <string>

namespace gimbal {

// Installs the handlers (the `gimbal` program does, at start; tests and libraries do not).
void install_interrupt_handlers();

// The flag the handlers set (for SimulateOptions::stop), and what it says.
const std::atomic<bool>* interrupt_flag();
inline bool interrupt_requested() { return interrupt_flag()->load(std::memory_order_relaxed); }
int interrupt_signal();              // 0 when none arrived
std::string interrupt_signal_name(); // "SIGINT", "SIGTERM" or ""
int interrupt_exit_code();           // 128 + the signal (0 when none arrived)

// Thrown at the next frame once a signal arrived; the CLI maps it to interrupt_exit_code().
struct Interrupted : std::runtime_error {
  using std::runtime_error::runtime_error;
};
// Throws Interrupted("<what> interrupted by SIGINT") when a signal arrived.
void throw_if_interrupted(const std::string& what);

// Test hook: raise the flag as the handler would (signal number `sig`), or clear it.
void request_interrupt_for_testing(int sig);
void clear_interrupt_for_testing();

}  // namespace gimbal
