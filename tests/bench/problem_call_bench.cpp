// The C++ side of python/bench/overhead.py: the same calls the Python module makes, made
// directly on the library. Run: build/tests/bench/problem_call_bench --benchmark_repetitions=5
#include <benchmark/benchmark.h>

#include <vector>

#include "objective/budgeted_problem.hpp"
#include "objective/gait_problem.hpp"
#include "objective/test_functions.hpp"

namespace {

using gaitopt::objective::TestFunction;
using gaitopt::objective::TestProblem;

// One evaluation of the manual genome under the default settings.
void BM_GaitEvaluateManual(benchmark::State& state) {
  const gaitopt::objective::GaitProblem problem{gaitopt::objective::GaitSettings{}};
  const std::vector<double> x(65, 0.5);
  for (auto _ : state) benchmark::DoNotOptimize(problem.Evaluate(x));
}
BENCHMARK(BM_GaitEvaluateManual)->Unit(benchmark::kMillisecond)->UseRealTime();

// The sphere in 65 dimensions: a call that costs next to nothing, so that the module's own
// cost per call (conversion, GIL, dict) stands out against it.
void BM_SphereEvaluate65(benchmark::State& state) {
  const TestProblem problem(TestFunction::kSphere, 65);
  const std::vector<double> x(65, 0.5);
  for (auto _ : state) benchmark::DoNotOptimize(problem.Evaluate(x));
}
BENCHMARK(BM_SphereEvaluate65)->Unit(benchmark::kMicrosecond);

// The same through the budget wrapper (what Budget.evaluate calls).
void BM_SphereBudgetedEvaluate65(benchmark::State& state) {
  const TestProblem problem(TestFunction::kSphere, 65);
  const std::vector<double> x(65, 0.5);
  gaitopt::objective::BudgetedProblem budgeted(problem, 1L << 62);
  for (auto _ : state) benchmark::DoNotOptimize(budgeted.Evaluate(x));
}
BENCHMARK(BM_SphereBudgetedEvaluate65)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
