// Soak: evaluates many seeded genomes of the gait objective and reports what went wrong. The
// genomes are the corner-like extremes (the 2^4 corners of gains x {ks, kd} and angles x
// {steps 1-4, steps 5-7}, alternating 0/1, the manual 0.5) followed by uniform draws from [0,1]^65.
// Reports failures and infeasibility by reason, the count of NaN fitness among successful
// simulations and of non-finite penalized values (both must be 0), the slowest evaluation, and
// the process's RSS after each checkpoint (it must stay flat). Exit status 1 when a NaN or
// non-finite penalized value was seen.
//
//   build/tests/bench/soak [--count 10000] [--threads 2] [--seed 1] [--checkpoint 1000]
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "objective/gait_problem.hpp"
#include "objective/thread_pool.hpp"

namespace {

using gaitopt::objective::Evaluation;
using gaitopt::objective::GaitProblem;
using gaitopt::objective::GaitSettings;
using gaitopt::objective::kGaitDimension;

// Resident set size now (VmRSS) and its peak (VmHWM), kB, from /proc/self/status.
std::pair<long, long> Rss() {
  std::ifstream in("/proc/self/status");
  std::string line;
  long rss = -1, hwm = -1;
  while (std::getline(in, line)) {
    if (line.rfind("VmRSS:", 0) == 0) rss = std::atol(line.c_str() + 6);
    if (line.rfind("VmHWM:", 0) == 0) hwm = std::atol(line.c_str() + 6);
  }
  return {rss, hwm};
}

struct Genome {
  std::string kind;
  std::vector<double> x;
};

std::vector<Genome> Genomes(long count, std::uint64_t seed) {
  std::vector<Genome> out;
  const int n = kGaitDimension;
  // Genes 0, 1: ks, kd. Genes 2 + 9(s-1) + (j-1): joint j at step s (1..7).
  for (int corner = 0; corner < 16; ++corner) {
    std::vector<double> x(n);
    x[0] = corner & 1;
    x[1] = (corner >> 1) & 1;
    for (int i = 2; i < n; ++i) x[i] = i < 2 + 9 * 4 ? (corner >> 2) & 1 : (corner >> 3) & 1;
    out.push_back({"corner " + std::to_string(corner), x});
  }
  std::vector<double> alt(n), alt2(n);
  for (int i = 0; i < n; ++i) alt[i] = i % 2, alt2[i] = 1 - i % 2;
  out.push_back({"alternating 0,1", alt});
  out.push_back({"alternating 1,0", alt2});
  std::vector<double> manual(n, 0.5);
  out.push_back({"manual", manual});
  manual[0] = manual[1] = 0;
  out.push_back({"manual angles, gains 0", manual});
  manual[0] = manual[1] = 1;
  out.push_back({"manual angles, gains 1", manual});
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  while (static_cast<long>(out.size()) < count) {
    std::vector<double> x(n);
    for (auto& v : x) v = u(rng);
    out.push_back({"uniform", x});
  }
  out.resize(static_cast<size_t>(count));
  return out;
}

// A reason without its numbers ("body fell to 0.12 m ..." -> "body fell to"), for grouping.
std::string ReasonKind(const std::string& reason) {
  const auto cut = reason.find_first_of("0123456789(=:");
  std::string kind = reason.substr(0, cut);
  while (!kind.empty() && kind.back() == ' ') kind.pop_back();
  return kind;
}

long Arg(int argc, char** argv, const char* name, long fallback) {
  for (int i = 1; i + 1 < argc; ++i)
    if (!std::strcmp(argv[i], name)) return std::atol(argv[i + 1]);
  return fallback;
}

}  // namespace

int main(int argc, char** argv) {
  const long count = Arg(argc, argv, "--count", 10000);
  const int threads = static_cast<int>(Arg(argc, argv, "--threads", 2));
  const auto seed = static_cast<std::uint64_t>(Arg(argc, argv, "--seed", 1));
  const long checkpoint = std::max(1L, Arg(argc, argv, "--checkpoint", 1000));
  if (count < 1 || threads < 1) {
    std::fprintf(stderr, "soak: --count and --threads must be >= 1\n");
    return 2;
  }
  const GaitProblem problem{GaitSettings{}};
  const std::vector<Genome> genomes = Genomes(count, seed);
  gaitopt::objective::ThreadPool pool(threads);
  // Per-checkpoint results, folded into the counts below: memory does not grow with the count.
  std::vector<Evaluation> results(static_cast<size_t>(std::min(checkpoint, count)));
  std::vector<double> seconds(genomes.size());
  std::map<std::string, long> failures, infeasible;
  long nan_fitness = 0, nonfinite_penalized = 0, feasible = 0, failed = 0;
  std::string slowest_failure;
  double slowest_seconds = -1;

  const auto [rss0, hwm0] = Rss();
  std::printf("soak: %ld genomes (%d threads, seed %llu), RSS before %ld kB\n", count, threads,
              static_cast<unsigned long long>(seed), rss0);
  std::printf("%12s %10s %12s %12s %10s\n", "evaluations", "wall_s", "rss_kB", "peak_rss_kB",
              "evals/s");
  const auto start = std::chrono::steady_clock::now();
  std::vector<long> rss_at;
  for (long done = 0; done < count;) {
    const long n = std::min(checkpoint, count - done);
    pool.ParallelFor(static_cast<size_t>(n), [&](size_t k) {
      const size_t i = static_cast<size_t>(done) + k;
      const auto t0 = std::chrono::steady_clock::now();
      results[k] = problem.Evaluate(genomes[i].x);
      seconds[i] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    });
    for (long k = 0; k < n; ++k) {
      const Evaluation& e = results[static_cast<size_t>(k)];
      const size_t i = static_cast<size_t>(done + k);
      if (!e.failure.empty()) {
        ++failed;
        ++failures[ReasonKind(e.failure)];
      } else if (std::isnan(e.value)) {
        ++nan_fitness;  // a simulation that did not fail must give a number
      }
      if (!std::isfinite(e.penalized)) ++nonfinite_penalized;
      if (e.feasible) {
        ++feasible;
      } else if (e.failure.empty()) {
        ++infeasible[ReasonKind(e.infeasible_reason)];
      }
      if (seconds[i] > slowest_seconds) {
        slowest_seconds = seconds[i];
        slowest_failure = e.failure;
      }
    }
    done += n;
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const auto [rss, hwm] = Rss();
    rss_at.push_back(rss);
    std::printf("%12ld %10.1f %12ld %12ld %10.1f\n", done, wall, rss, hwm,
                static_cast<double>(done) / wall);
    std::fflush(stdout);
  }
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  const size_t slowest =
      static_cast<size_t>(std::max_element(seconds.begin(), seconds.end()) - seconds.begin());
  std::vector<double> sorted = seconds;
  std::sort(sorted.begin(), sorted.end());
  const double median = sorted[sorted.size() / 2];

  std::printf("\nevaluations        %ld in %.1f s (%.1f evals/s)\n", count, wall,
              static_cast<double>(count) / wall);
  std::printf("feasible           %ld\n", feasible);
  std::printf("failed simulations %ld\n", failed);
  for (const auto& [reason, n] : failures) std::printf("  failure: %-40s %ld\n", reason.c_str(), n);
  for (const auto& [reason, n] : infeasible)
    std::printf("  infeasible: %-37s %ld\n", reason.c_str(), n);
  std::printf("NaN fitness (simulation not failed)  %ld\n", nan_fitness);
  std::printf("non-finite penalized values          %ld\n", nonfinite_penalized);
  std::printf("evaluation time    median %.4f s, slowest %.4f s (#%zu, %s%s%s)\n", median,
              seconds[slowest], slowest, genomes[slowest].kind.c_str(),
              slowest_failure.empty() ? "" : ", ", slowest_failure.c_str());
  const auto [rss_end, hwm_end] = Rss();
  std::printf(
      "RSS                first checkpoint %ld kB, last %ld kB (growth %ld kB), peak %ld kB\n",
      rss_at.front(), rss_at.back(), rss_at.back() - rss_at.front(), hwm_end);
  return nan_fitness == 0 && nonfinite_penalized == 0 ? 0 : 1;
}
