#include "results/statistics.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "objective/input_error.hpp"
#include "results/ranked_table.hpp"
#include "results/summary_statistics.hpp"

namespace gaitopt::results {
namespace {

TEST(MannWhitney, ScipyDocumentationExampleExact) {
  // SciPy's mannwhitneyu documentation (from Conover): U1 = 17, p = 0.1111 (exact).
  const MannWhitney r = MannWhitneyU({19, 22, 16, 29, 24}, {20, 11, 17, 12});
  EXPECT_DOUBLE_EQ(r.u, 17);
  EXPECT_TRUE(r.exact);
  EXPECT_NEAR(r.p, 0.1111111111, 1e-9);
}

TEST(MannWhitney, HollanderWolfeExampleAsInRsWilcoxTest) {
  // R's ?wilcox.test, Hollander & Wolfe (1973) p. 69: W = 35, p-value = 0.2544 (exact).
  const MannWhitney r = MannWhitneyU({0.80, 0.83, 1.89, 1.04, 1.45, 1.38, 1.91, 1.64, 0.73, 1.46},
                                     {1.15, 0.88, 0.90, 0.74, 1.21});
  EXPECT_DOUBLE_EQ(r.u, 35);
  EXPECT_NEAR(r.p, 0.2544122544, 1e-9);
}

TEST(MannWhitney, TiesUseTheNormalApproximationWithCorrections) {
  // SciPy 1.10 mannwhitneyu(..., method='asymptotic'): U = 4.5, p = 0.064146618734.
  const MannWhitney r = MannWhitneyU({1, 2, 2, 3, 4}, {2, 3, 5, 6, 6, 7});
  EXPECT_DOUBLE_EQ(r.u, 4.5);
  EXPECT_FALSE(r.exact);
  EXPECT_NEAR(r.p, 0.06414661873, 1e-9);
}

TEST(MannWhitney, InfiniteValuesRankAtTheEnds) {
  const double inf = 1.0 / 0.0;
  const MannWhitney r = MannWhitneyU({inf, 5, 6}, {1, 2, -inf});
  EXPECT_DOUBLE_EQ(r.u, 9);
  EXPECT_NEAR(r.p, 0.1, 1e-12);  // 2 / C(6,3)
}

// COCO's ERT by a known answer: runs that hit the target at 10 and 30 and one that never did in
// its 100 evaluations spent 10 + 100 + 30 = 140 evaluations for 2 successes: ERT 70; the median
// first hit of the successful runs 20.
TEST(TargetHits, ErtCountsAFailedRunsEvaluationsAndTheMedianOnlyTheSuccesses) {
  const auto hits = gaitopt::results::SummarizeHits({10, 0, 30}, {100, 100, 60});
  EXPECT_EQ(hits.runs, 3u);
  EXPECT_EQ(hits.successes, 2u);
  EXPECT_DOUBLE_EQ(hits.ert, 70.0);
  EXPECT_DOUBLE_EQ(hits.median_evaluations, 20.0);
  const auto none = gaitopt::results::SummarizeHits({0, 0}, {50, 50});
  EXPECT_EQ(none.successes, 0u);
  EXPECT_TRUE(std::isnan(none.ert));
  EXPECT_TRUE(std::isnan(none.median_evaluations));
}

TEST(Holm, AdjustsInStepDownOrderAndKeepsInputOrder) {
  const auto adjusted = HolmAdjust({0.01, 0.04, 0.03, 0.005});
  // Sorted: 0.005*4 = 0.02, 0.01*3 = 0.03, 0.03*2 = 0.06, max(0.04*1, 0.06) = 0.06.
  ASSERT_EQ(adjusted.size(), 4u);
  EXPECT_NEAR(adjusted[0], 0.03, 1e-12);
  EXPECT_NEAR(adjusted[1], 0.06, 1e-12);
  EXPECT_NEAR(adjusted[2], 0.06, 1e-12);
  EXPECT_NEAR(adjusted[3], 0.02, 1e-12);
  EXPECT_NEAR(HolmAdjust({0.01, 0.9})[0], 0.02, 1e-12);
  EXPECT_EQ(HolmAdjust({0.01, 0.9})[1], 0.9);
  EXPECT_EQ(HolmAdjust({0.6, 0.7})[0], 1.0);  // capped
}

TEST(A12, MatchesItsDefinition) {
  EXPECT_DOUBLE_EQ(VarghaDelaneyA12({1, 2, 3}, {1, 2, 3}), 0.5);
  EXPECT_DOUBLE_EQ(VarghaDelaneyA12({4, 5}, {1, 2}), 1.0);
  EXPECT_DOUBLE_EQ(VarghaDelaneyA12({1, 2}, {4, 5}), 0.0);
  // {1,3} vs {2}: 3 > 2 wins, 1 < 2 loses -> 0.5; {2,3} vs {2}: tie + win -> 0.75.
  EXPECT_DOUBLE_EQ(VarghaDelaneyA12({2, 3}, {2}), 0.75);
  EXPECT_STREQ(A12Magnitude(0.75), "large");
  EXPECT_STREQ(A12Magnitude(0.52), "negligible");
}

TEST(Significance, SmallestAttainablePIsTwoOverTheBinomialCoefficient) {
  EXPECT_NEAR(SmallestAttainableP(3, 3), 0.1, 1e-12);        // 2 / C(6, 3)
  EXPECT_NEAR(SmallestAttainableP(5, 5), 2.0 / 252, 1e-12);  // 2 / C(10, 5)
  EXPECT_NEAR(SmallestAttainableP(15, 15), 2.0 / 155117520, 1e-18);
  EXPECT_NEAR(SmallestAttainableP(2, 4), 2.0 / 15, 1e-12);
}

TEST(Significance, WarnsWhenNoPairCanSurviveHolmAndNamesTheSeedsThatCould) {
  // 11 optimizers: 55 pairs; 3 seeds give 55 * 0.1 -> 1, 6 seeds 55 * 2/924 = 0.119,
  // 7 seeds 55 * 2/3432 = 0.032.
  const auto w = SignificanceWarning(11, 3);
  ASSERT_TRUE(w.has_value());
  EXPECT_NE(w->find("with 3 seeds"), std::string::npos) << *w;
  EXPECT_NE(w->find("smallest attainable Mann-Whitney p is 0.1"), std::string::npos) << *w;
  EXPECT_NE(w->find("55 pairs"), std::string::npos) << *w;
  EXPECT_NE(w->find("7 seeds or more"), std::string::npos) << *w;
  EXPECT_TRUE(SignificanceWarning(11, 6).has_value());
  EXPECT_FALSE(SignificanceWarning(11, 7).has_value());
  // 4 optimizers, 6 pairs: 5 seeds give 6 * 2/252 = 0.048 < 0.05; 4 seeds 6 * 2/70 = 0.17.
  EXPECT_FALSE(SignificanceWarning(4, 5).has_value());
  EXPECT_NE(SignificanceWarning(4, 4)->find("5 seeds or more"), std::string::npos);
  EXPECT_FALSE(SignificanceWarning(1, 1).has_value());
}

// Runs of `name` with these final values (maximized).
void AddRuns(std::vector<RunRecord>& runs, const std::string& name,
             const std::vector<double>& finals) {
  for (size_t i = 0; i < finals.size(); ++i) {
    RunRecord r;
    r.optimizer = name;
    r.seed = i + 1;
    r.evaluations = 1;
    r.best_feasible = {finals[i]};
    r.final_best_feasible = finals[i];
    runs.push_back(r);
  }
}

TEST(Control, TestsTheControlAgainstEachOtherWithHolmOverThosePairsOnly) {
  ReportSpec spec;
  spec.optimizers = {"a", "b", "c", "d"};
  spec.budget = 1;
  std::vector<RunRecord> runs;
  AddRuns(runs, "a", {10, 11, 12, 13, 14, 15});
  AddRuns(runs, "b", {0, 1, 2, 3, 4, 5});             // a beats b completely
  AddRuns(runs, "c", {9.5, 10.5, 11.5, 12.5, 1, 2});  // overlaps a
  AddRuns(runs, "d", {20, 21, 22, 23, 24, 25});       // beats a completely
  const auto all = Pairwise(spec, runs);
  const auto control = AgainstControl(spec, runs, "a");
  ASSERT_EQ(control.size(), 3u);
  EXPECT_EQ(control[0].b, "b");
  EXPECT_EQ(control[2].b, "d");
  std::vector<double> raw;
  for (const auto& s : control) {
    EXPECT_EQ(s.a, "a");
    // The same test as among all pairs (a is first there too) ...
    const auto same = std::find_if(all.begin(), all.end(),
                                   [&](const PairStats& t) { return t.a == "a" && t.b == s.b; });
    ASSERT_NE(same, all.end());
    EXPECT_EQ(s.test.p, same->test.p);
    EXPECT_EQ(s.a12, same->a12);
    // ... but Holm over 3 pairs, not 6: never a larger adjusted p.
    EXPECT_LE(s.p_holm, same->p_holm);
    raw.push_back(s.test.p);
  }
  const auto holm = HolmAdjust(raw);
  for (size_t k = 0; k < control.size(); ++k) EXPECT_EQ(control[k].p_holm, holm[k]);
  // 6 vs 6 without overlap: p = 2/C(12,6) = 0.00216; 3 pairs: 0.0065, significant; among all 6
  // pairs the two complete separations (and b < d) adjust by 6, 5, 4.
  EXPECT_NEAR(control[0].test.p, 2.0 / 924, 1e-12);
  EXPECT_NEAR(control[0].p_holm, 3 * 2.0 / 924, 1e-12);
  EXPECT_DOUBLE_EQ(control[0].a12, 1.0);
  EXPECT_DOUBLE_EQ(control[2].a12, 0.0);
  EXPECT_NE(ControlCsv(spec, runs, "a").find("\na,d,6,6,"), std::string::npos);
  EXPECT_EQ(ControlCsvName("pagmo.xnes"), "stats_vs_pagmo.xnes.csv");
  EXPECT_EQ(ControlCsvName("a>b"), "stats_vs_a+b.csv");
  try {
    AgainstControl(spec, runs, "e");
    FAIL() << "no error";
  } catch (const objective::InputError& e) {
    EXPECT_STREQ(e.what(), "control 'e' has no runs in this campaign: expected one of a, b, c, d");
  }
}

TEST(RankedTable, ALargeFieldKeepsOneLinePerOptimizerWithEveryWin) {
  // 30 optimizers, each beating every later one completely (long "better than" lists).
  ReportSpec spec;
  spec.budget = 1;
  std::vector<RunRecord> runs;
  for (int k = 0; k < 30; ++k) {
    const std::string name = "optimizer_with_a_long_name_" + std::to_string(k);
    spec.optimizers.push_back(name);
    std::vector<double> finals;
    for (int i = 0; i < 15; ++i) finals.push_back(1000.0 - 20.0 * k + i);
    AddRuns(runs, name, finals);
  }
  const std::string table = RankedTable(spec, runs);
  EXPECT_EQ(std::count(table.begin(), table.end(), '\n'), 31);
  std::istringstream lines(table);
  std::string line;
  std::getline(lines, line);  // the header
  for (int k = 0; k < 30; ++k) {
    ASSERT_TRUE(std::getline(lines, line));
    const std::string name = "optimizer_with_a_long_name_" + std::to_string(k);
    EXPECT_EQ(
        line.substr(0, 5 + name.size()),
        std::to_string(k + 1) + std::string(4 - std::to_string(k + 1).size(), ' ') + " " + name);
    // Every later optimizer is listed as beaten, the last one included.
    if (k < 29) {
      EXPECT_NE(line.find("optimizer_with_a_long_name_29 (p="), std::string::npos) << line;
    }
  }
  const std::string control = ControlTable(spec, runs, spec.optimizers[0]);
  EXPECT_EQ(std::count(control.begin(), control.end(), '\n'), 31);
}

TEST(Quantile, InterpolatesLikeNumpy) {
  EXPECT_DOUBLE_EQ(Quantile({1, 2, 3, 4}, 0.5), 2.5);
  EXPECT_DOUBLE_EQ(Quantile({1, 2, 3, 4}, 0.25), 1.75);
  EXPECT_DOUBLE_EQ(Quantile({7}, 0.75), 7);
}

}  // namespace
}  // namespace gaitopt::results
