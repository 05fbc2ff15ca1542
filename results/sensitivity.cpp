#include "results/sensitivity.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

namespace gaitopt::results {

std::vector<OatPoint> OneAtATime(const objective::Problem& problem, const std::vector<double>& base,
                                 const std::vector<int>& parameters, int points,
                                 objective::ThreadPool& pool) {
  std::vector<OatPoint> design;
  for (int p : parameters)
    for (int k = 0; k < points; ++k)
      design.push_back({p, static_cast<double>(k) / (points - 1), {}});
  pool.ParallelFor(design.size(), [&](size_t i) {
    std::vector<double> x = base;
    x[design[i].parameter] = design[i].value;
    design[i].evaluation = problem.Evaluate(x);
  });
  return design;
}

namespace {

double Score(const objective::Evaluation& e) {
  return std::isfinite(e.value) ? e.value : e.penalized;
}

}  // namespace

MorrisEffects Morris(const objective::Problem& problem, const std::vector<double>& base,
                     double radius, int trajectories, int levels, std::uint64_t seed,
                     objective::ThreadPool& pool) {
  const int n = problem.Dimension();
  std::vector<double> lo(n), width(n);
  for (int j = 0; j < n; ++j) {
    lo[j] = std::max(0.0, base[j] - radius);
    width[j] = std::min(1.0, base[j] + radius) - lo[j];
  }
  const int jump = levels / 2;  // Delta in grid steps: levels / (2 (levels - 1)) of the width
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<int> level(0, levels - 1);

  // Design: per trajectory the start point and then one factor moved per point.
  std::vector<std::vector<double>> points;
  std::vector<int> moved;         // factor moved to reach point i (-1 for a start)
  std::vector<double> step_size;  // signed Delta in x units
  for (int r = 0; r < trajectories; ++r) {
    std::vector<int> grid(n);
    for (auto& g : grid) g = level(rng);
    std::vector<int> order(n);
    std::iota(order.begin(), order.end(), 0);
    std::shuffle(order.begin(), order.end(), rng);
    auto to_x = [&](const std::vector<int>& g) {
      std::vector<double> x(n);
      for (int j = 0; j < n; ++j) x[j] = lo[j] + width[j] * g[j] / (levels - 1);
      return x;
    };
    points.push_back(to_x(grid));
    moved.push_back(-1);
    step_size.push_back(0);
    for (int j : order) {
      const int direction = grid[j] + jump <= levels - 1 ? 1 : -1;
      grid[j] += direction * jump;
      points.push_back(to_x(grid));
      moved.push_back(j);
      step_size.push_back(direction * width[j] * jump / (levels - 1));
    }
  }
  std::vector<double> values(points.size());
  pool.ParallelFor(points.size(),
                   [&](size_t i) { values[i] = Score(problem.Evaluate(points[i])); });

  MorrisEffects m;
  m.mu_star.assign(n, 0);
  m.mu.assign(n, 0);
  m.sigma.assign(n, 0);
  std::vector<std::vector<double>> effects(n);
  for (size_t i = 0; i < points.size(); ++i) {
    if (moved[i] < 0 || step_size[i] == 0) continue;
    effects[moved[i]].push_back((values[i] - values[i - 1]) / step_size[i]);
  }
  for (int j = 0; j < n; ++j) {
    const auto& ee = effects[j];
    if (ee.empty()) continue;
    const double count = static_cast<double>(ee.size());
    for (double e : ee) {
      m.mu[j] += e / count;
      m.mu_star[j] += std::abs(e) / count;
    }
    double var = 0;
    for (double e : ee) var += (e - m.mu[j]) * (e - m.mu[j]);
    m.sigma[j] = ee.size() > 1 ? std::sqrt(var / (count - 1)) : 0.0;
  }
  m.evaluations = static_cast<long>(points.size());
  return m;
}

}  // namespace gaitopt::results
