// The 2-D hypervolume archive: exact against brute force, and its incremental front.
#include "results/hypervolume.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>

namespace gaitopt::results {
namespace {

// Brute force: the union of the boxes [p, r) on the grid of every coordinate (O(n^3)).
double BruteForceHypervolume(const std::vector<Costs2>& points, Costs2 r) {
  std::set<double> xs{r.f0}, ys{r.f1};
  for (const auto& p : points) {
    if (p.f0 < r.f0 && p.f1 < r.f1) {
      xs.insert(p.f0);
      ys.insert(p.f1);
    }
  }
  const std::vector<double> x(xs.begin(), xs.end()), y(ys.begin(), ys.end());
  double volume = 0;
  for (size_t i = 0; i + 1 < x.size(); ++i) {
    for (size_t j = 0; j + 1 < y.size(); ++j) {
      const bool covered = std::any_of(points.begin(), points.end(), [&](const Costs2& p) {
        return p.f0 <= x[i] && p.f1 <= y[j] && p.f0 < r.f0 && p.f1 < r.f1;
      });
      if (covered) volume += (x[i + 1] - x[i]) * (y[j + 1] - y[j]);
    }
  }
  return volume;
}

// Coordinates on a grid of 1/64 (with duplicates and points beyond the reference), so that every
// area is exact in double: incremental, from-scratch and brute force must agree to the bit.
TEST(Hypervolume, ExactlyTheBruteForceAreaOnRandomSetsWithTiesAndOutsiders) {
  std::mt19937_64 rng(19);
  std::uniform_int_distribution<int> coordinate(0, 80);
  const Costs2 reference{1.0, 1.0};
  for (int trial = 0; trial < 300; ++trial) {
    const int n = 1 + trial % 60;
    std::vector<Costs2> points;
    Front2D front(reference);
    for (int i = 0; i < n; ++i) {
      points.push_back({coordinate(rng) / 64.0, coordinate(rng) / 64.0});
      front.Insert(points.back());
      // After every insert, as the trace reports it.
      ASSERT_EQ(front.Hypervolume(), BruteForceHypervolume(points, reference))
          << "trial " << trial << " point " << i;
    }
    EXPECT_EQ(Hypervolume2D(points, reference), BruteForceHypervolume(points, reference));
  }
}

TEST(Hypervolume, RealValuedSetsAgreeWithBruteForceToRounding) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-0.2, 1.1);
  const Costs2 reference{-0.1 + 1.0, 0.6};
  for (int trial = 0; trial < 100; ++trial) {
    std::vector<Costs2> points;
    Front2D front(reference);
    for (int i = 0; i < 40; ++i) {
      points.push_back({u(rng), u(rng) * 0.6});
      front.Insert(points.back());
    }
    const double brute = BruteForceHypervolume(points, reference);
    EXPECT_NEAR(front.Hypervolume(), brute, 1e-12);
    EXPECT_NEAR(Hypervolume2D(points, reference), brute, 1e-12);
  }
}

TEST(Hypervolume, FrontKeepsOnlyNonDominatedPointsInsideTheReferenceBox) {
  Front2D front({10, 10});
  EXPECT_TRUE(front.Insert({2, 8}));
  EXPECT_TRUE(front.Insert({8, 2}));
  EXPECT_FALSE(front.Insert({3, 9}));   // dominated by (2, 8)
  EXPECT_FALSE(front.Insert({2, 8}));   // a duplicate adds nothing
  EXPECT_FALSE(front.Insert({10, 1}));  // not better than the reference in f0
  EXPECT_FALSE(front.Insert({std::nan(""), 1}));
  EXPECT_TRUE(front.Insert({5, 5}));
  EXPECT_EQ(front.Size(), 3u);
  EXPECT_EQ(front.Hypervolume(), 2 * 8 + 3 * 5 + 3 * 2.0);  // slabs 2..5, 5..8, 8..10
  EXPECT_TRUE(front.Insert({1, 1}));                        // dominates all three
  EXPECT_EQ(front.Size(), 1u);
  EXPECT_EQ(front.Hypervolume(), 81.0);
  EXPECT_EQ(front.Points().front().f0, 1.0);
}

TEST(Hypervolume, SameFirstCostSmallerSecondReplacesThePoint) {
  Front2D front({4, 4});
  EXPECT_TRUE(front.Insert({1, 3}));
  EXPECT_TRUE(front.Insert({1, 2}));
  EXPECT_EQ(front.Size(), 1u);
  EXPECT_EQ(front.Hypervolume(), 6.0);
}

// IGD+ by hand: for z = (0, 1) the nearest worse-direction distance of (0.5, 1.5) is
// |(0.5, 0.5)|, for z = (1, 0) it is |(0, 1.5)|; a front that weakly dominates every reference
// point scores 0 (IGD would not), and an empty set is NaN.
TEST(IgdPlus, WorkedExampleAndDominatingFrontsScoreZero) {
  const std::vector<Costs2> reference{{0, 1}, {1, 0}};
  EXPECT_DOUBLE_EQ(IgdPlus2D({{0.5, 1.5}}, reference), (std::sqrt(0.5) + 1.5) / 2);
  EXPECT_DOUBLE_EQ(IgdPlus2D({{1, 2}, {2, 1}}, reference), std::sqrt(2.0));  // (1, 1) off each
  EXPECT_EQ(IgdPlus2D(reference, reference), 0.0);
  EXPECT_EQ(IgdPlus2D({{-1, -1}}, reference), 0.0);
  EXPECT_EQ(IgdPlus2D({{0, 0.5}, {0.5, 0}}, reference), 0.0);
  EXPECT_TRUE(std::isnan(IgdPlus2D({}, reference)));
  EXPECT_TRUE(std::isnan(IgdPlus2D(reference, {})));
}

// Weak Pareto compliance on random sets: worsening every point of a set (each cost by a random
// amount >= 0) never lowers its IGD+, and adding points never raises it.
TEST(IgdPlus, WorseningASetNeverImprovesItsIgdPlus) {
  std::mt19937_64 rng(23);
  std::uniform_real_distribution<double> u(0, 1), delta(0, 0.3);
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<Costs2> reference, a;
    for (int i = 0; i < 12; ++i) reference.push_back({u(rng), u(rng)});
    for (int i = 0; i < 1 + trial % 9; ++i) a.push_back({u(rng), u(rng)});
    std::vector<Costs2> worse = a;
    for (auto& p : worse) p = {p.f0 + delta(rng), p.f1 + delta(rng)};
    const double base = IgdPlus2D(a, reference);
    EXPECT_LE(base, IgdPlus2D(worse, reference)) << "trial " << trial;
    std::vector<Costs2> more = a;
    more.push_back({u(rng), u(rng)});
    EXPECT_LE(IgdPlus2D(more, reference), base) << "trial " << trial;
  }
}

}  // namespace
}  // namespace gaitopt::results
