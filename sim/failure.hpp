// Why a simulated walk could not be measured: a value with a reason, never a crash.
#pragma once

namespace gaitopt::sim {

// Why a walk could not be measured. kNone means the walk ran to the end.
enum class Failure {
  kNone,
  // A position, orientation or velocity became NaN or infinite.
  kNonFinite,
  // A body moved implausibly fast or far (solver blow-up).
  kExplosion,
  // The ODE stepper reported an error.
  kSolverError,
};

// Name of a failure ("none", "non_finite", "explosion", "solver_error").
const char* FailureName(Failure failure);

}  // namespace gaitopt::sim
