// One robust evaluation (objective.robust = mean over K = 8 instances, default walk) on 1 and 2
// threads: the K walks of the point run in parallel through the thread pool (Problem::Parts).
// Run (side by side, one binary):
//   build/tests/bench/robust_bench --benchmark_repetitions=5
//   --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include "objective/robust_problem.hpp"
#include "objective/thread_pool.hpp"

namespace {

using gaitopt::objective::GaitSettings;

GaitSettings RobustSettings(int instances) {
  GaitSettings settings;
  settings.suite.robust = gaitopt::objective::RobustMode::kMean;
  settings.suite.instances = instances;
  return settings;
}

// Arg 0: threads; arg 1: instances K. One point per iteration, as a steady-state optimizer asks.
void BM_RobustEvaluation(benchmark::State& state) {
  const gaitopt::objective::RobustProblem problem(RobustSettings(static_cast<int>(state.range(1))));
  gaitopt::objective::ThreadPool pool(static_cast<int>(state.range(0)));
  const std::vector<std::vector<double>> x = {std::vector<double>(65, 0.5)};
  for (auto _ : state) benchmark::DoNotOptimize(pool.EvaluateBatch(problem, x));
  state.counters["robust_evals_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["walks_per_s"] = benchmark::Counter(
      static_cast<double>(state.iterations() * state.range(1)), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_RobustEvaluation)
    ->ArgNames({"threads", "instances"})
    ->Args({1, 8})
    ->Args({2, 8})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
