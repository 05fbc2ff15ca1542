#include "sim/failure.hpp"

namespace gaitopt::sim {

const char* FailureName(Failure failure) {
  switch (failure) {
    case Failure::kNone:
      return "none";
    case Failure::kNonFinite:
      return "non_finite";
    case Failure::kExplosion:
      return "explosion";
    case Failure::kSolverError:
      return "solver_error";
  }
  return "unknown";
}

}  // namespace gaitopt::sim
