#include "sim/interrupt.hpp"

#include <atomic>
#include <csignal>
#include <cstdio>

namespace crater {

namespace {
// Read by every thread of a sweep; lock-free, so safe to store from a handler.
std::atomic<int> g_signal{0};
static_assert(std::atomic<int>::is_always_lock_free);

extern "C" void on_interrupt(int sig) {
  if (g_signal.load()) {  // the second one: the user means it
    std::signal(sig, SIG_DFL);
    std::raise(sig);
    return;
  }
  g_signal.store(sig);
}
}  // namespace

void install_interrupt_handlers() {
  struct sigaction sa {};
  sa.sa_handler = on_interrupt;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESTART;  // a write() to ffmpeg or HDF5 in progress completes
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

int interrupt_signal() { return g_signal.load(std::memory_order_relaxed); }

std::string interrupted_message(std::int64_t step, double time) {
  char buf[200];
  std::snprintf(buf, sizeof buf, "interrupted by %s at step %lld (t = %.6g s)",
                interrupt_signal() == SIGTERM ? "SIGTERM" : "SIGINT", static_cast<long long>(step), time);
  return buf;
}

}  // namespace crater
