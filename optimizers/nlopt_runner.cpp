#include "optimizers/nlopt_runner.hpp"

#include <cmath>
#include <cstring>
#include <exception>
#include <random>

namespace gaitopt::optimizers {
namespace {

// State shared by the objective and constraint callbacks of one optimize() call.
struct CallbackState {
  objective::BudgetedProblem* problem = nullptr;
  nlopt::opt* opt = nullptr;
  bool native_constraints = false;
  // The last evaluated point: NLopt asks for the constraint at the point it just evaluated.
  std::vector<double> last_x;
  objective::Evaluation last;
  std::exception_ptr error;
  bool budget_exhausted = false;
};

// Evaluates x through the budgeted problem (or reuses the last evaluation at the same x).
const objective::Evaluation& EvaluateCached(CallbackState& s, const double* x, unsigned n) {
  if (s.last_x.size() == n && std::memcmp(s.last_x.data(), x, n * sizeof(double)) == 0)
    return s.last;
  std::vector<double> point(x, x + n);
  for (auto& v : point) v = std::clamp(v, 0.0, 1.0);
  s.last = s.problem->Evaluate(point);
  s.last_x.assign(x, x + n);
  return s.last;
}

// The wall between NLopt's C code and ours: runs body, and on any exception records it (or the
// end of the budget), force-stops NLopt and returns a value NLopt ignores.
template <typename Body>
double Guarded(CallbackState& s, Body body) {
  try {
    return body();
  } catch (const objective::BudgetExhausted&) {
    s.budget_exhausted = true;
  } catch (...) {
    s.error = std::current_exception();
  }
  s.opt->force_stop();
  return HUGE_VAL;
}

double Objective(unsigned n, const double* x, double* /*grad*/, void* data) {
  auto& s = *static_cast<CallbackState*>(data);
  return Guarded(s, [&] {
    const objective::Evaluation& e = EvaluateCached(s, x, n);
    if (s.native_constraints && std::isfinite(e.value))
      return ToCost(s.problem->GetSense(), e.value);
    return s.problem->Cost(e);
  });
}

double Constraint(unsigned n, const double* x, double* /*grad*/, void* data) {
  auto& s = *static_cast<CallbackState*>(data);
  return Guarded(s, [&] { return EvaluateCached(s, x, n).constraints.at(0); });
}

}  // namespace

std::pair<Termination, std::string> RunNlopt(const NloptSetup& setup,
                                             objective::BudgetedProblem& problem,
                                             const RunContext& context) {
  const unsigned n = static_cast<unsigned>(problem.Dimension());
  std::mt19937_64 rng(context.seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<double> x = context.x0 ? *context.x0 : problem.Inner().Centre();
  std::string last_message;
  for (std::uint64_t attempt = 0; problem.Remaining() > 0; ++attempt) {
    nlopt::opt opt(setup.algorithm, n);
    opt.set_lower_bounds(std::vector<double>(n, 0.0));
    opt.set_upper_bounds(std::vector<double>(n, 1.0));
    opt.set_population(static_cast<unsigned>(setup.population));
    if (setup.xtol_rel > 0) opt.set_xtol_rel(setup.xtol_rel);
    if (setup.local) {
      nlopt::opt local(*setup.local, n);
      local.set_xtol_rel(setup.local_xtol_rel);
      opt.set_local_optimizer(local);
    }
    // ftol/xtol stop early on a fixed-budget comparison: rely on maxeval only.
    opt.set_maxeval(static_cast<int>(std::min<long>(problem.Remaining(), 2000000000L)));
    CallbackState state;
    state.problem = &problem;
    state.opt = &opt;
    state.native_constraints = setup.native_constraints;
    opt.set_min_objective(Objective, &state);
    if (setup.native_constraints) {
      for (int c = 0; c < problem.NumConstraints(); ++c) {
        if (c > 0) throw std::logic_error("NLopt runner: only one inequality constraint is wired");
        opt.add_inequality_constraint(Constraint, &state, 0.0);
      }
    }
    nlopt::srand(DeriveSeed(context.seed, attempt));  // thread-local, not reset by NLopt
    const long before = problem.Used();
    double value = 0;
    try {
      opt.optimize(x, value);
      last_message =
          "NLopt returned code " + std::to_string(static_cast<int>(opt.last_optimize_result()));
    } catch (const nlopt::forced_stop&) {
      // Our callbacks stopped it: the budget ran out or an error is stored.
    } catch (const nlopt::roundoff_limited&) {
      last_message = "NLopt stopped on round-off";  // converged as far as it can: restart
    } catch (const std::runtime_error& e) {
      if (!state.error && !state.budget_exhausted) {
        return {Termination::kFailed, std::string("NLopt failed: ") + e.what()};
      }
    }
    if (state.error) std::rethrow_exception(state.error);
    if (problem.Used() == before) {
      return {Termination::kStalled, "NLopt stopped without evaluating (" + last_message + ")"};
    }
    for (auto& v : x) v = unit(rng);  // restart point if budget remains
  }
  return {Termination::kBudgetExhausted, ""};
}

}  // namespace gaitopt::optimizers
