// Process- and thread-level ODE setup, and the thread-local random stream used by QuickStep.
#pragma once

namespace gaitopt::sim {

// Initializes ODE once per process (dInitODE2) and allocates the calling thread's ODE data on
// its first call in that thread (released when the thread ends). Safe to call often.
void EnsureOdeReadyForThisThread();

// Resets the calling thread's ODE random stream (used by QuickStep's constraint reordering).
void ResetOdeRandomStream(unsigned long seed);

// True when libode's own calls to dRand/dRandInt reach gaitopt's thread-local generator, i.e.
// when QuickStep is deterministic per thread. Checked through libode's dRandReal.
bool OdeRandomIsThreadLocal();

// The ODE version this was built against and its configuration string.
const char* OdeVersion();
const char* OdeConfiguration();

}  // namespace gaitopt::sim
