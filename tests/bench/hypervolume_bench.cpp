// What the hypervolume column costs a two-objective trace per evaluation, against what the
// evaluation itself costs. Run: build/tests/bench/hypervolume_bench --benchmark_repetitions=5
// --benchmark_report_aggregates_only=true (medians are the figures the README quotes).
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "objective/gait2_problem.hpp"
#include "results/hypervolume.hpp"

namespace {

using gaitopt::results::Costs2;
using gaitopt::results::Front2D;

// A stream of points approaching a front of distance against sway (more distance costs more sway,
// as a run's evaluations do): each iteration inserts one and reads the hypervolume, the trace's
// work per evaluation. state.range(0) is the number of points inserted before timing; front_size
// is the archive's size at the end (points on the front are never dominated, so it grows).
void BM_FrontInsertAndHypervolume(benchmark::State& state) {
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> u(0, 1);
  auto next = [&](double progress) {
    const double t = u(rng), slack = (1 - progress) * u(rng) + 1e-3 * u(rng);
    return Costs2{-(0.3 * t) - 0.01 + slack, 0.5 * t * t + 0.01 + slack};
  };
  Front2D front({0, 0.6});
  const long warm = state.range(0);
  for (long i = 0; i < warm; ++i) front.Insert(next(static_cast<double>(i) / warm));
  for (auto _ : state) {
    front.Insert(next(1.0));
    benchmark::DoNotOptimize(front.Hypervolume());
  }
  state.counters["front_size"] = static_cast<double>(front.Size());
}
BENCHMARK(BM_FrontInsertAndHypervolume)->Arg(0)->Arg(2000)->Arg(20000);

// One gait2 evaluation of the manual genome under the default settings: the unit of cost.
void BM_Gait2EvaluateManual(benchmark::State& state) {
  const gaitopt::objective::Gait2Problem problem{gaitopt::objective::GaitSettings{}};
  const std::vector<double> x(65, 0.5);
  for (auto _ : state) benchmark::DoNotOptimize(problem.Evaluate(x));
}
BENCHMARK(BM_Gait2EvaluateManual)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
