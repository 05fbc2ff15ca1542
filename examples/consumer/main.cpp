// Evaluates the manual gait, runs CMA-ES on the gait for a fixed budget and prints the best,
// using only the installed gaitopt package. Usage: gait_consumer [budget] [KEY=VALUE ...]
// (settings as in `gaitopt --set`, e.g. sim.step_time=0.1 for a shorter walk, or
// objective.robust=mean objective.instances=4 for the robust objective over 4 robot instances).
#include <cstdlib>
#include <iostream>
#include <stdexcept>
#include <string>

#include "objective/budgeted_problem.hpp"
#include "objective/gait2_problem.hpp"
#include "objective/gait_problem.hpp"
#include "objective/gait_settings.hpp"
#include "objective/objective_factory.hpp"
#include "objective/thread_pool.hpp"
#include "optimizers/registry.hpp"
#include "results/hypervolume.hpp"
#include "sim/ode_runtime.hpp"

int main(int argc, char** argv) {
  namespace objective = gaitopt::objective;
  namespace optimizers = gaitopt::optimizers;
  try {
    const long budget = argc > 1 ? std::stol(argv[1]) : 200;
    objective::GaitSettings settings;
    for (int i = 2; i < argc; ++i) {
      const std::string kv = argv[i];
      const auto eq = kv.find('=');
      if (eq == std::string::npos) throw std::invalid_argument("'" + kv + "': expected KEY=VALUE");
      if (auto problem = objective::ApplySetting(settings, kv.substr(0, eq), kv.substr(eq + 1)))
        throw *problem;
    }
    if (auto problem = settings.Validate()) throw *problem;
    // The gait on one robot, or the robust objective when objective.robust is set.
    const auto owned = objective::MakeGaitObjective(settings);
    const objective::GaitProblem& gait = *owned;
    std::cout << "walks per evaluation: " << gait.Parts() << "\n";

    const objective::Evaluation manual = gait.Evaluate(gait.Centre());
    std::cout << "manual gait: fitness " << manual.value << " distance "
              << gait.ManualWalk().distance_m << " m\n";

    objective::ThreadPool pool(2);
    objective::BudgetedProblem budgeted(gait, budget, &pool);
    const auto cmaes = optimizers::MakeOptimizer("cmaes", {});
    const optimizers::RunResult result = cmaes->Run(budgeted, {1, std::nullopt});
    std::cout << "cmaes: " << result.evaluations << " evaluations ("
              << result.evaluations * gait.Parts() << " walks), best fitness " << result.best.value
              << (result.best.feasible ? " (feasible)" : " (infeasible)") << "\n";
    // The two-objective gait (distance, sway) under pagmo's NSGA-II, on one robot: the feasible
    // non-dominated set's hypervolume against the problem's reference point.
    bool two_ok = true;
    if (gait.Parts() == 1) {
      const objective::Gait2Problem two(settings);
      const auto ref = objective::ToCosts(two.ObjectiveSenses(), two.ReferencePoint());
      gaitopt::results::Front2D front({ref[0], ref[1]});
      objective::BudgetedProblem budgeted2(two, 40, &pool);
      const auto nsga2 = optimizers::MakeOptimizer("pagmo.nsga2", {});
      const optimizers::RunResult r2 = nsga2->Run(budgeted2, {1, std::nullopt});
      // The best points are all this example keeps; a campaign's trace inserts every evaluation.
      for (const auto* e : {&r2.best, r2.best_feasible ? &*r2.best_feasible : nullptr}) {
        if (!e || !e->feasible) continue;
        const auto c = objective::ToCosts(two.ObjectiveSenses(), e->objectives);
        front.Insert({c[0], c[1]});
      }
      std::cout << "pagmo.nsga2 on gait2: " << r2.evaluations << " evaluations, hypervolume "
                << front.Hypervolume() << " m^2\n";
      two_ok = r2.evaluations == 40;
    }
    // libode's QuickStep must draw from gaitopt's per-thread stream (the exported dRand*).
    std::cout << "ODE random stream thread-local: "
              << (gaitopt::sim::OdeRandomIsThreadLocal() ? "yes" : "no") << "\n";
    const bool ok = two_ok && result.evaluations == budget &&
                    (manual.feasible || gait.Parts() > 1) && gaitopt::sim::OdeRandomIsThreadLocal();
    return ok ? EXIT_SUCCESS : EXIT_FAILURE;
  } catch (const std::exception& e) {
    std::cerr << "gait_consumer: " << e.what() << "\n";
    return 2;
  }
}
