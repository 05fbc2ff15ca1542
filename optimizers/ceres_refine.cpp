#include "optimizers/ceres_refine.hpp"

#include <ceres/ceres.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace gaitopt::optimizers {

std::optional<objective::InputError> CeresOptions::Validate() const {
  return ValidateFields("ceres", CeresFields(), *this);
}

const std::vector<OptionField<CeresOptions>>& CeresFields() {
  using O = CeresOptions;
  static const std::vector<OptionField<O>> fields = {
      RealField<O>("step", "central-difference step (box units)", &O::step, 0, 0.5, true, true),
      IntField<O>("lbfgs_rank", "L-BFGS memory", &O::lbfgs_rank, 1, 100),
      RealField<O>("probe_sigma", "std of probes/restart perturbation (box units)", &O::probe_sigma,
                   0, 1, true),
  };
  return fields;
}

namespace {

// x = (1 + sin u) / 2 maps R onto [0,1]; dx/du = cos(u) / 2.
double ToBox(double u) { return 0.5 * (1.0 + std::sin(u)); }
double FromBox(double x) { return std::asin(std::clamp(2.0 * x - 1.0, -1.0, 1.0)); }

// The cost and its central-difference gradient, all points of one gradient in one batch.
class BoxedCost : public ceres::FirstOrderFunction {
 public:
  BoxedCost(objective::BudgetedProblem& problem, double step) : problem_(problem), step_(step) {}
  int NumParameters() const override { return problem_.Dimension(); }

  bool Evaluate(const double* u, double* cost, double* gradient) const override {
    const int n = problem_.Dimension();
    std::vector<double> x(n);
    for (int i = 0; i < n; ++i) x[i] = ToBox(u[i]);
    const long needed = gradient ? 2L * n + 1 : 1;
    if (problem_.Remaining() < needed) {
      out_of_budget_ = true;
      return false;  // Ceres treats this as a failed evaluation and stops or backtracks
    }
    std::vector<std::vector<double>> points{x};
    std::vector<double> lo(n), hi(n);
    if (gradient) {
      for (int i = 0; i < n; ++i) {
        lo[i] = std::max(0.0, x[i] - step_);
        hi[i] = std::min(1.0, x[i] + step_);
        std::vector<double> a = x, b = x;
        a[i] = lo[i];
        b[i] = hi[i];
        points.push_back(std::move(a));
        points.push_back(std::move(b));
      }
    }
    const auto evaluations = problem_.EvaluateBatch(points);
    *cost = problem_.Cost(evaluations[0]);
    if (gradient) {
      for (int i = 0; i < n; ++i) {
        const double df_dx =
            (problem_.Cost(evaluations[2 + 2 * i]) - problem_.Cost(evaluations[1 + 2 * i])) /
            (hi[i] - lo[i]);
        gradient[i] = df_dx * 0.5 * std::cos(u[i]);  // chain rule through x = (1 + sin u)/2
      }
    }
    return std::isfinite(*cost);
  }

  bool OutOfBudget() const { return out_of_budget_; }

 private:
  objective::BudgetedProblem& problem_;
  double step_;
  mutable bool out_of_budget_ = false;
};

}  // namespace

std::pair<Termination, std::string> CeresRefine::DoRun(objective::BudgetedProblem& problem,
                                                       const RunContext& context) const {
  const int n = problem.Dimension();
  std::mt19937_64 rng(context.seed);
  std::normal_distribution<double> probe(0.0, options_.probe_sigma);
  std::vector<double> start = context.x0 ? *context.x0 : problem.Inner().Centre();
  std::string report;

  // Ceres runs while a gradient is affordable; each rerun starts near the best point so far.
  while (problem.Remaining() >= 2L * n + 1) {
    std::vector<double> u(n);
    for (int i = 0; i < n; ++i) u[i] = FromBox(start[i]);
    auto* function = new BoxedCost(problem, options_.step);  // owned by the GradientProblem
    ceres::GradientProblem gradient_problem(function);
    ceres::GradientProblemSolver::Options solver_options;
    solver_options.line_search_direction_type = ceres::LBFGS;
    solver_options.max_lbfgs_rank = options_.lbfgs_rank;
    solver_options.max_num_iterations = 1000000;
    solver_options.function_tolerance = 1e-12;
    solver_options.gradient_tolerance = 1e-14;
    solver_options.parameter_tolerance = 1e-14;
    solver_options.logging_type = ceres::SILENT;
    ceres::GradientProblemSolver::Summary summary;
    const long before = problem.Used();
    ceres::Solve(solver_options, gradient_problem, u.data(), &summary);
    report = summary.message;
    if (problem.Used() == before) break;
    // Perturb the best point for the next run (a converged L-BFGS would repeat itself).
    start = problem.Best()->x;
    for (auto& v : start) v = std::clamp(v + probe(rng), 0.0, 1.0);
  }
  // Spend a remainder too small for a gradient on Gaussian probes around the best point.
  while (problem.Remaining() > 0) {
    std::vector<double> x = problem.Best() ? problem.Best()->x : start;
    for (auto& v : x) v = std::clamp(v + probe(rng), 0.0, 1.0);
    problem.Evaluate(x);
  }
  return {Termination::kBudgetExhausted,
          "used the whole budget of " + std::to_string(problem.Budget()) + " evaluations " +
              (report.empty() ? "(no Ceres run: the budget was smaller than one gradient, " +
                                    std::to_string(2L * n + 1) +
                                    " evaluations, and went to probes around the start)"
                              : "(last Ceres run: " + report + ")")};
}

}  // namespace gaitopt::optimizers
