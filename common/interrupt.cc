#include "common/interrupt.h"

#include <csignal>
#include <cstring>

namespace gimbal {

namespace {

std::atomic<bool> g_requested{false};
std::atomic<int> g_signal{0};

// Async-signal-safe: lock-free atomics and sigaction only. SA_RESTART keeps the writes of the
// frame in progress going (a write interrupted by EINTR could leave half a CSV row).
extern "C" void on_signal(int sig) {
  if (g_requested.load()) {  // the second signal: the default action, now
    struct sigaction dfl;
    std::memset(&dfl, 0, sizeof dfl);
    dfl.sa_handler = SIG_DFL;
    sigaction(sig, &dfl, nullptr);
    raise(sig);
    return;
  }
  g_signal.store(sig);
  g_requested.store(true);
}

}  // namespace

void install_interrupt_handlers() {
  struct sigaction sa;
  std::memset(&sa, 0, sizeof sa);
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);  // one handler at a time: SIGINT and SIGTERM blocked while it runs
  sigaddset(&sa.sa_mask, SIGINT);
  sigaddset(&sa.sa_mask, SIGTERM);
  sa.sa_flags = SA_RESTART;
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

const std::atomic<bool>* interrupt_flag() { return &g_requested; }

int interrupt_signal() { return g_requested.load() ? g_signal.load() : 0; }

std::string interrupt_signal_name() {
  switch (interrupt_signal()) {
    case SIGINT: return "SIGINT";
    case SIGTERM: return "SIGTERM";
    case 0: return "";
    default: return "signal " + std::to_string(interrupt_signal());
  }
}

int interrupt_exit_code() { return interrupt_signal() ? 128 + interrupt_signal() : 0; }

void throw_if_interrupted(const std::string& what) {
  if (interrupt_requested()) throw Interrupted(what + " interrupted by " + interrupt_signal_name());
}

void request_interrupt_for_testing(int sig) {
  g_signal.store(sig);
  g_requested.store(true);
}

void clear_interrupt_for_testing() {
  g_requested.store(false);
  g_signal.store(0);
}

}  // namespace gimbal
