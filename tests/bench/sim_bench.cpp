// Throughput of the gait objective: evaluations per second on 1 and 2 threads, and the cost of
// one physics step. Run: build/tests/bench/sim_bench --benchmark_repetitions=5
#include <benchmark/benchmark.h>

#include <random>

#include "objective/gait_problem.hpp"
#include "objective/thread_pool.hpp"

namespace {

using gaitopt::objective::GaitProblem;
using gaitopt::objective::GaitSettings;

std::vector<std::vector<double>> Genomes(int count) {
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> u(0.3, 0.7);
  std::vector<std::vector<double>> xs(count, std::vector<double>(65));
  for (auto& x : xs)
    for (auto& v : x) v = u(rng);
  return xs;
}

long PhysicsStepsPerEvaluation(const GaitSettings& s) {
  return s.sim.SettleSteps() + 16L * s.sim.cycles * s.sim.PhysicsStepsPerGaitStep();
}

// One evaluation of the default cycle (settle + 16 steps), single thread.
void BM_EvaluateDefaultCycle(benchmark::State& state) {
  const GaitSettings settings;
  const GaitProblem problem(settings);
  const std::vector<double> x(65, 0.5);
  for (auto _ : state) benchmark::DoNotOptimize(problem.Evaluate(x));
  state.counters["evals_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["us_per_physics_step"] = benchmark::Counter(
      static_cast<double>(state.iterations() * PhysicsStepsPerEvaluation(settings)),
      benchmark::Counter::kIsRate | benchmark::Counter::kInvert, benchmark::Counter::kIs1000);
  state.SetLabel("exact solver (dWorldStep), dt 6.25 ms");
}
BENCHMARK(BM_EvaluateDefaultCycle)->Unit(benchmark::kMillisecond)->UseRealTime();

// A batch of 16 genomes on N threads: evaluations per second of wall time.
void BM_BatchOnThreads(benchmark::State& state) {
  const GaitProblem problem{GaitSettings{}};
  const auto xs = Genomes(16);
  gaitopt::objective::ThreadPool pool(static_cast<int>(state.range(0)));
  std::vector<gaitopt::objective::Evaluation> out(xs.size());
  for (auto _ : state) {
    pool.ParallelFor(xs.size(), [&](size_t i) { out[i] = problem.Evaluate(xs[i]); });
    benchmark::DoNotOptimize(out.data());
  }
  state.counters["evals_per_s"] = benchmark::Counter(
      static_cast<double>(state.iterations() * xs.size()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_BatchOnThreads)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
