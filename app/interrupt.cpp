#include "app/interrupt.hpp"

#include <signal.h>
#include <time.h>

namespace gaitopt::app {

namespace {

std::atomic<bool> g_stop{false};
std::atomic<int> g_signal{0};
// When the first stop signal came (CLOCK_MONOTONIC, ns).
std::atomic<long long> g_first_ns{0};

long long NowNs() {
  timespec t{};
  clock_gettime(CLOCK_MONOTONIC, &t);  // async-signal-safe (POSIX)
  return static_cast<long long>(t.tv_sec) * 1000000000LL + t.tv_nsec;
}

extern "C" void OnSignal(int signal_number) {
  if (!g_stop.load()) {
    g_first_ns.store(NowNs());
    g_signal.store(signal_number);
    g_stop.store(true);
    return;
  }
  // A copy of the same stop that a wrapper repeats (`timeout -s INT` signals the child and then
  // its process group) counts once; a second signal after kRepeatWindowNs kills at once.
  if (NowNs() - g_first_ns.load() < kRepeatWindowNs) return;
  ::signal(signal_number, SIG_DFL);
  ::raise(signal_number);
}

}  // namespace

const std::atomic<bool>* InterruptFlag() {
  static const bool installed = [] {
    struct sigaction action = {};
    action.sa_handler = OnSignal;
    sigemptyset(&action.sa_mask);
    sigaction(SIGINT, &action, nullptr);
    sigaction(SIGTERM, &action, nullptr);
    return true;
  }();
  (void)installed;
  return &g_stop;
}

int InterruptExitCode() {
  const int s = g_signal.load();
  return 128 + (s ? s : SIGINT);
}

}  // namespace gaitopt::app
