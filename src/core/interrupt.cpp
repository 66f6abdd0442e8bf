#include "core/interrupt.hpp"

#include <csignal>
#include <ctime>

namespace hygear {

namespace {
constexpr int kStopSignals[] = {SIGINT, SIGTERM, SIGHUP};
volatile std::sig_atomic_t g_signal = 0;
std::timespec g_first{};  // when the first request arrived (CLOCK_MONOTONIC)

double seconds_since_first() {
  std::timespec now{};
  clock_gettime(CLOCK_MONOTONIC, &now);  // async-signal-safe (POSIX)
  return double(now.tv_sec - g_first.tv_sec) + 1e-9 * double(now.tv_nsec - g_first.tv_nsec);
}

// The first request sets the flag. A repeat within a second is the same request delivered twice
// (a scheduler signals the whole job while `hygear sweep` forwards it to its points); a later
// one ends the process with the signal's default action.
extern "C" void on_stop_signal(int sig) {
  if (g_signal == 0) {
    clock_gettime(CLOCK_MONOTONIC, &g_first);
    g_signal = sig;
    return;
  }
  if (seconds_since_first() < 1.0) return;
  for (int s : kStopSignals) std::signal(s, SIG_DFL);
  std::raise(sig);
}
}  // namespace

void install_interrupt_handler() {
  for (int s : kStopSignals) std::signal(s, on_stop_signal);
}
bool interrupted() {
  return g_signal != 0;
}
int interrupt_signal() {
  return g_signal;
}
int interrupted_exit_code() {
  return g_signal != 0 ? 128 + g_signal : 0;
}

}  // namespace hygear
