#include "sim/ode_runtime.hpp"

#include <ode/ode.h>

#include <cstdint>
#include <mutex>

// ODE keeps one process-wide seed for dRand, which QuickStep uses to shuffle constraints: two
// threads stepping worlds would then race on it and results would depend on timing. libode calls
// dRand/dRandInt through its PLT, so these definitions (exported from the executable, see
// sim/CMakeLists.txt) take their place with a per-thread stream. Numerical recipe LCG constants.
namespace {
thread_local std::uint32_t tl_ode_seed = 0;
}  // namespace

extern "C" {
unsigned long dRand(void) {
  tl_ode_seed = 1664525u * tl_ode_seed + 1013904223u;
  return tl_ode_seed;
}
unsigned long dRandGetSeed(void) { return tl_ode_seed; }
void dRandSetSeed(unsigned long s) { tl_ode_seed = static_cast<std::uint32_t>(s); }
int dRandInt(int n) {
  // Multiply-shift maps the 32-bit draw onto 0..n-1 without modulo bias from low bits.
  const std::uint64_t draw = static_cast<std::uint32_t>(dRand());
  return static_cast<int>((draw * static_cast<std::uint64_t>(n)) >> 32);
}
}

namespace gaitopt::sim {
namespace {

// Frees the thread's ODE data when the thread exits.
struct ThreadOdeData {
  ThreadOdeData() { dAllocateODEDataForThread(dAllocateMaskAll); }
  ~ThreadOdeData() { dCleanupODEAllDataForThread(); }
};

}  // namespace

void EnsureOdeReadyForThisThread() {
  static std::once_flag init_once;
  std::call_once(init_once, [] { dInitODE2(0); });
  thread_local ThreadOdeData thread_data;
  (void)thread_data;
}

const char* OdeVersion() { return GAITOPT_ODE_VERSION; }

const char* OdeConfiguration() { return dGetConfiguration(); }

void ResetOdeRandomStream(unsigned long seed) { dRandSetSeed(seed); }

bool OdeRandomIsThreadLocal() {
  // dRandReal lives in libode and calls dRand through the PLT: if ours is in use, its value is
  // our next draw scaled to [0, 1].
  const std::uint32_t saved = tl_ode_seed;
  tl_ode_seed = 12345u;
  const double from_ode = static_cast<double>(dRandReal());
  const std::uint32_t expected = 1664525u * 12345u + 1013904223u;
  tl_ode_seed = saved;
  return from_ode ==
         static_cast<double>(static_cast<dReal>(expected) / static_cast<dReal>(0xffffffff));
}

}  // namespace gaitopt::sim
