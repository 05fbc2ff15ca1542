// The landscape features (results/landscape_features) against known answers: the sphere's
// quadratic and linear fits, a linear function, a bimodal y, the invariances their definitions
// promise; the sample designs reproducible from their seed; gaitopt landscape's records the
// same on any thread count.
#include "experiments/landscape.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <random>

#include "cli_util.hpp"
#include "results/landscape_features.hpp"

namespace gaitopt {
namespace {

using results::LandscapeFeature;
using results::LandscapeSample;
using testing_util::FreshDir;
using testing_util::RunGaitopt;
using testing_util::Slurp;

// Features by name; a name that is not there fails the test (at() throws).
struct Features {
  std::map<std::string, double> values;
  double operator[](const std::string& name) const { return values.at(name); }
  double at(const std::string& name) const { return values.at(name); }
};

Features ByName(const std::vector<LandscapeFeature>& features) {
  Features out;
  for (const auto& f : features) out.values[f.name] = f.value;
  return out;
}

LandscapeSample Sample(int points, int dimension, std::uint64_t seed,
                       double (*f)(const std::vector<double>&)) {
  LandscapeSample s{experiments::SampleDesign("uniform", points, dimension, seed), {}};
  for (const auto& x : s.x) s.y.push_back(f(x));
  return s;
}

double Sphere(const std::vector<double>& x) {
  double s = 0;
  for (double v : x) s += 16 * (v - 0.75) * (v - 0.75);  // gaitopt's sphere, optimum at 0.75
  return s;
}

double Linear(const std::vector<double>& x) {
  double s = 3.0;
  for (size_t i = 0; i < x.size(); ++i) s += (static_cast<double>(i) + 1) * x[i];
  return s;
}

TEST(LandscapeFeatures, TheSpheresQuadraticFitIsExactAndItsLinearFitMatchesItsClosedForm) {
  const auto f = ByName(results::MetaModelFeatures(Sample(4000, 5, 1, Sphere)));
  EXPECT_NEAR(f["ela_meta.quad_simple.adj_r2"], 1.0, 1e-12);
  EXPECT_NEAR(f["ela_meta.quad_w_interact.adj_r2"], 1.0, 1e-12);
  EXPECT_NEAR(f["ela_meta.quad_simple.cond"], 1.0, 1e-9);  // every square's coefficient 16
  // Population R^2 of the linear fit of sum (x - 0.75)^2 on uniform x: per coordinate
  // cov(x, (x - c)^2)^2 / var(x) / var((x - c)^2) = (1/48) / 0.0263889 = 0.78947.
  EXPECT_NEAR(f["ela_meta.lin_simple.adj_r2"], 0.78947, 0.02);
  const auto far = ByName(results::FitnessDistanceFeatures(Sample(500, 5, 2, Sphere)));
  EXPECT_GT(far["fdc.cor_best"], 0.8);
}

// Adjusted R^2 at a size where its degrees of freedom show: 6 points in one dimension, fitted by
// a line (p = 1): adj = 1 - (1 - r^2) (N - 1) / (N - p - 1) = 1 - (1 - r^2) 5 / 4, with r the
// sample correlation, computed here independently. (N - 1) / (N - p) or N / (N - p - 1) would
// be off by 0.03 or more.
TEST(LandscapeFeatures, AdjustedRSquaredOfALineHasItsDegreesOfFreedomExactly) {
  LandscapeSample s;
  const std::vector<double> xs = {0.1, 0.2, 0.4, 0.5, 0.7, 0.9};
  const std::vector<double> ys = {1.0, 1.4, 1.1, 2.0, 1.7, 2.6};
  for (size_t i = 0; i < xs.size(); ++i) {
    s.x.push_back({xs[i]});
    s.y.push_back(ys[i]);
  }
  double mx = 0, my = 0;
  for (size_t i = 0; i < xs.size(); ++i) {
    mx += xs[i] / 6;
    my += ys[i] / 6;
  }
  double sxy = 0, sxx = 0, syy = 0;
  for (size_t i = 0; i < xs.size(); ++i) {
    sxy += (xs[i] - mx) * (ys[i] - my);
    sxx += (xs[i] - mx) * (xs[i] - mx);
    syy += (ys[i] - my) * (ys[i] - my);
  }
  const double r2 = sxy * sxy / (sxx * syy);
  const auto f = ByName(results::MetaModelFeatures(s));
  EXPECT_NEAR(f["ela_meta.lin_simple.adj_r2"], 1.0 - (1.0 - r2) * 5.0 / 4.0, 1e-12);
  EXPECT_NEAR(f["ela_meta.lin_simple.intercept"], my - sxy / sxx * mx, 1e-12);
}

TEST(LandscapeFeatures, ALinearFunctionsLinearFitIsExactWithItsCoefficients) {
  const auto f = ByName(results::MetaModelFeatures(Sample(300, 4, 3, Linear)));
  EXPECT_NEAR(f["ela_meta.lin_simple.adj_r2"], 1.0, 1e-12);
  EXPECT_NEAR(f["ela_meta.lin_simple.intercept"], 3.0, 1e-9);
  EXPECT_NEAR(f["ela_meta.lin_simple.coef.min"], 1.0, 1e-9);
  EXPECT_NEAR(f["ela_meta.lin_simple.coef.max"], 4.0, 1e-9);
  EXPECT_NEAR(f["ela_meta.lin_simple.coef.max_by_min"], 4.0, 1e-9);
  // Too few points for a model: NaN, not a number made up.
  const auto small = ByName(results::MetaModelFeatures(Sample(8, 4, 3, Linear)));
  EXPECT_TRUE(std::isnan(small["ela_meta.quad_simple.adj_r2"]));  // 9 terms, 8 points
  EXPECT_FALSE(std::isnan(small["ela_meta.lin_simple.adj_r2"]));
}

TEST(LandscapeFeatures, TheDistributionCountsPeaksAndKnowsSkewness) {
  std::mt19937_64 rng(5);
  std::normal_distribution<double> noise(0.0, 1.0);
  std::vector<double> two, one;
  for (int i = 0; i < 400; ++i) two.push_back(noise(rng) + (i % 2 ? 20.0 : 0.0));
  for (int i = 0; i < 400; ++i) one.push_back(noise(rng));
  EXPECT_EQ(ByName(results::DistributionFeatures(two))["ela_distr.number_of_peaks"], 2);
  EXPECT_EQ(ByName(results::DistributionFeatures(one))["ela_distr.number_of_peaks"], 1);
  // e1071 type 3 on {1, 2, 3, 10}: m2 = 12.5, m3 = 52.5 ((n - 1)/n)^(3/2) / m2^(3/2) ...
  const auto d = ByName(results::DistributionFeatures({1, 2, 3, 10}));
  const double n = 4, mean = 4, m2 = (9 + 4 + 1 + 36) / n, m3 = (-27 - 8 - 1 + 216) / n;
  EXPECT_NEAR(d["ela_distr.skewness"], m3 / std::pow(m2, 1.5) * std::pow((n - 1) / n, 1.5), 1e-12);
  (void)mean;
}

TEST(LandscapeFeatures, ShiftingAndScalingYChangeOnlyWhatTheirDefinitionsSay) {
  const LandscapeSample base = Sample(300, 3, 7, Sphere);
  LandscapeSample moved = base, scaled = base;
  for (double& y : moved.y) y += 1000.0;
  for (double& y : scaled.y) y *= 10.0;
  const auto a = ByName(results::LandscapeFeatures(base, 1));
  const auto b = ByName(results::LandscapeFeatures(moved, 1));
  const auto c = ByName(results::LandscapeFeatures(scaled, 1));
  for (const char* name :
       {"ela_distr.skewness", "ela_distr.kurtosis", "ela_distr.number_of_peaks",
        "ela_meta.lin_simple.adj_r2", "ela_meta.quad_simple.adj_r2", "disp.ratio_mean_10",
        "disp.diff_median_25", "nbc.nn_nb.mean_ratio", "nbc.nb_fitness.cor", "fdc.cor_best",
        "ela_level.mmce_lda_25", "ela_level.mmce_qda_50"}) {
    EXPECT_NEAR(a.at(name), b.at(name), 1e-6 * (1 + std::abs(a.at(name)))) << name << " (shift)";
    EXPECT_NEAR(a.at(name), c.at(name), 1e-6 * (1 + std::abs(a.at(name)))) << name << " (scale)";
  }
  // Information content: slopes do not see a shift; a factor 10 moves the thresholds by one
  // decade (to the grid's spacing of 20/999 decades).
  EXPECT_EQ(a.at("ic.h_max"), b.at("ic.h_max"));
  EXPECT_EQ(a.at("ic.m0"), c.at("ic.m0"));
  EXPECT_NEAR(c.at("ic.eps_s"), a.at("ic.eps_s") + 1, 0.03);
  EXPECT_NEAR(c.at("ic.h_max"), a.at("ic.h_max"), 0.01);
  // A flat landscape holds no information.
  LandscapeSample flat = base;
  for (double& y : flat.y) y = 2.0;
  const auto f = ByName(results::InformationContentFeatures(flat, 1));
  EXPECT_EQ(f["ic.h_max"], 0.0);
  EXPECT_EQ(f["ic.m0"], 0.0);
}

TEST(LandscapeFeatures, LevelSetsAHyperplaneIsLinearABallQuadratic) {
  // y = x0: the best 25 % lie beyond a hyperplane, which LDA finds up to its equal-covariance
  // bias (its boundary sits at x0 = 0.294 for these classes, not 0.25: 4.4 % of the points).
  const auto linear = ByName(results::LevelSetFeatures(
      Sample(400, 3, 9, [](const std::vector<double>& x) { return x[0]; }), 1));
  EXPECT_LT(linear["ela_level.mmce_lda_25"], 0.08);
  // The sphere: the best 10 % fill a ball around the optimum, which only QDA can bound.
  const auto ball = ByName(results::LevelSetFeatures(Sample(800, 3, 10, Sphere), 1));
  EXPECT_LT(ball["ela_level.mmce_qda_10"], 0.05);
  EXPECT_GT(ball["ela_level.mmce_lda_10"], ball["ela_level.mmce_qda_10"]);
  EXPECT_GT(ball["ela_level.lda_qda_10"], 1.0);
  // Too few points of the best class for QDA's covariance in 65 dimensions: NaN.
  const auto wide = ByName(results::LevelSetFeatures(Sample(200, 65, 11, Sphere), 1));
  EXPECT_TRUE(std::isnan(wide["ela_level.mmce_qda_10"]));
}

TEST(LandscapeDesign, EachDesignIsItsSeedsAndStratifiesAsDefined) {
  for (const char* design : {"lhs", "sobol", "uniform"}) {
    const auto a = experiments::SampleDesign(design, 64, 7, 11);
    EXPECT_EQ(a, experiments::SampleDesign(design, 64, 7, 11)) << design;
    EXPECT_NE(a, experiments::SampleDesign(design, 64, 7, 12)) << design;
    for (const auto& x : a)
      for (double v : x) EXPECT_TRUE(v >= 0 && v < 1) << design;
    if (std::string(design) == "uniform") continue;
    // LHS by construction, Sobol's first 2^6 points (shifted mod 1) by its (0, m, s)-net
    // property: each coordinate puts exactly one point in each stratum of width 1/64.
    for (int j = 0; j < 7; ++j) {
      std::vector<int> hits(64, 0);
      for (const auto& x : a) ++hits[static_cast<int>(x[j] * 64)];
      for (int h : hits) EXPECT_EQ(h, 1) << design << " coordinate " << j;
    }
  }
  EXPECT_THROW(experiments::SampleDesign("grid", 10, 2, 1), objective::InputError);
}

TEST(LandscapeCommand, TheSameRecordsOnAnyThreadCountAndBadInputRefused) {
  const std::string one = FreshDir("landscape1"), two = FreshDir("landscape2");
  const std::string args =
      "landscape --objective sphere,rastrigin --dim 4 --points 60 --seeds 2 --design sobol";
  const auto a = RunGaitopt(args + " --threads 1 --out " + one);
  ASSERT_EQ(a.exit_code, 0) << a.err;
  const auto b = RunGaitopt(args + " --threads 2 --out " + two);
  ASSERT_EQ(b.exit_code, 0) << b.err;
  EXPECT_EQ(Slurp(one + "/landscape.csv"), Slurp(two + "/landscape.csv"));
  EXPECT_EQ(Slurp(one + "/landscape_summary.csv"), Slurp(two + "/landscape_summary.csv"));
  EXPECT_NE(a.out.find("ela_meta.quad_simple.adj_r2"), std::string::npos) << a.out;
  EXPECT_NE(Slurp(one + "/landscape.csv").find("rastrigin,4,2,ic.h_max,"), std::string::npos);
  // gait2: one profile per objective from one sample (each its own costs).
  const std::string gait2 = FreshDir("landscape_gait2");
  const auto g = RunGaitopt(
      "landscape --objective gait2 --points 30 --threads 2 --set sim.step_time=0.1 --set "
      "sim.settle_time=0.1 --out " +
      gait2);
  ASSERT_EQ(g.exit_code, 0) << g.err;
  const std::string rows = Slurp(gait2 + "/landscape.csv");
  EXPECT_NE(rows.find("gait2.distance_m,65,1,fdc.cor_best,"), std::string::npos) << rows;
  EXPECT_NE(rows.find("gait2.sway_m,65,1,fdc.cor_best,"), std::string::npos) << rows;
  // The plot data reads the folder as a landscape, and plot draws its profile.
  const auto plot = RunGaitopt("plot " + one);
  ASSERT_EQ(plot.exit_code, 0) << plot.err;
  EXPECT_EQ(Slurp(one + "/landscape.png").substr(1, 3), "PNG");
  const auto bad = RunGaitopt("landscape --design grid --out " + FreshDir("landscape3"));
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("--design 'grid' is unknown: expected lhs, sobol or uniform"),
            std::string::npos)
      << bad.err;
  const auto few = RunGaitopt("landscape --objective sphere --points 5 --out " + FreshDir("l4"));
  EXPECT_EQ(few.exit_code, 2);
  EXPECT_NE(few.err.find("--points 5 is out of range: expected 10..10000"), std::string::npos)
      << few.err;
}

}  // namespace
}  // namespace gaitopt
