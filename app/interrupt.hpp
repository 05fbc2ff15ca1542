// Ctrl-C and SIGTERM: a stop request for the library instead of a silent death.
#pragma once

#include <atomic>

namespace gaitopt::app {

// Installs SIGINT and SIGTERM handlers (once) that set the returned flag; a second signal ends
// the process at once (the default action).
const std::atomic<bool>* InterruptFlag();
// 128 + the signal received (130 for SIGINT, 143 for SIGTERM), or 130 when none was.
int InterruptExitCode();

}  // namespace gaitopt::app
