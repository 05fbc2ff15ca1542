// Ctrl-C and SIGTERM: a stop request for the library instead of a silent death.
#pragma once

#include <atomic>

namespace gaitopt::app {

// A stop signal within this time of the first is a copy of it (a wrapper such as `timeout -s INT`
// sends it to the process and to its group) and counts once.
inline constexpr long long kRepeatWindowNs = 500'000'000;  // 0.5 s

// Installs SIGINT and SIGTERM handlers (once) that set the returned flag; a second signal more
// than kRepeatWindowNs after the first ends the process at once (the default action).
const std::atomic<bool>* InterruptFlag();
// 128 + the signal received (130 for SIGINT, 143 for SIGTERM), or 130 when none was.
int InterruptExitCode();

}  // namespace gaitopt::app
