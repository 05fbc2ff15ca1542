#include "app/interrupt.hpp"

#include <signal.h>

namespace gaitopt::app {

namespace {

std::atomic<bool> g_stop{false};
std::atomic<int> g_signal{0};

extern "C" void OnSignal(int signal_number) {
  g_signal.store(signal_number);
  g_stop.store(true);
  ::signal(signal_number, SIG_DFL);  // a second Ctrl-C kills at once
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
