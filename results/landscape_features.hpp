// Exploratory landscape analysis (ELA) of a sample: the standard features of a problem's
// landscape, computed from points and their values alone, named as the reference implementation
// (flacco, Kerschke & Trautmann 2019) names them.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace gaitopt::results {

// A sample of a problem: points in [0,1]^n and their values y, **minimized** (ELA's convention: a
// maximized problem gives its negated values).
struct LandscapeSample {
  std::vector<std::vector<double>> x;
  std::vector<double> y;
};

// One feature: its name (flacco's, e.g. "ela_meta.quad_simple.adj_r2") and value; NaN when the
// sample cannot give it (e.g. a model with more terms than points).
struct LandscapeFeature {
  std::string name;
  double value = 0;
};

// y-distribution (flacco's ela_distr; Mersmann et al., GECCO 2011): `ela_distr.skewness` and
// `ela_distr.kurtosis` (sample skewness b1 = m3 / s^3 and excess kurtosis b2 = m4 / s^4 - 3
// with s the standard deviation of divisor n - 1: e1071's type 3, flacco's default), and
// `ela_distr.number_of_peaks`: the modes of a Gaussian kernel density of y (512 points over
// [min - 3h, max + 3h], bandwidth h by Silverman's rule, R's bw.nrd0; flacco's default is
// Sheather-Jones) split at its local minima, counting those of mass > 0.01.
std::vector<LandscapeFeature> DistributionFeatures(const std::vector<double>& y);

// Meta-models (flacco's ela_meta): least-squares fits of y on x. `lin_simple`: linear, its
// `adj_r2`, `intercept`, `coef.min` and `coef.max` (smallest and largest |coefficient|) and
// `coef.max_by_min`; `lin_w_interact.adj_r2` (linear with every pairwise product);
// `quad_simple.adj_r2` (linear and squares) and `quad_simple.cond` (largest over smallest
// |square coefficient|); `quad_w_interact.adj_r2` (full quadratic). Adjusted R^2 =
// 1 - (1 - R^2)(N - 1)/(N - p - 1) with p terms besides the intercept; NaN when N <= p + 1.
std::vector<LandscapeFeature> MetaModelFeatures(const LandscapeSample& sample);

// Level sets (flacco's ela_level; Mersmann et al., GECCO 2011): the points whose y is at most
// y's q-quantile (q = 10, 25, 50 %) against the rest, classified by a linear (LDA, pooled
// covariance) and a quadratic (QDA, one covariance per class) discriminant with the classes'
// shares as priors; `ela_level.mmce_lda_QQ` and `ela_level.mmce_qda_QQ` are their
// misclassification errors by 10-fold cross-validation (folds drawn from `seed`), and
// `ela_level.lda_qda_QQ` their ratio. QDA needs more than n points per class in every fold (NaN
// otherwise); flacco's third classifier, MDA, is not computed.
std::vector<LandscapeFeature> LevelSetFeatures(const LandscapeSample& sample, std::uint64_t seed);

// Dispersion (flacco's disp; Lunacek & Whitley, GECCO 2006): for q in 2, 5, 10, 25 %, the
// points whose y is at most y's q-quantile (R's type 7), and the Euclidean distances between
// them against those of the whole sample: `disp.ratio_mean_QQ`, `disp.ratio_median_QQ` (ratio
// of the mean / median distance), `disp.diff_mean_QQ`, `disp.diff_median_QQ` (differences).
std::vector<LandscapeFeature> DispersionFeatures(const LandscapeSample& sample);

// Information content (flacco's ic; Munoz et al., IEEE TEVC 2015) of a walk through the sample
// in nearest-neighbour order from the point `seed` picks: the slopes (y_{i+1} - y_i) /
// |x_{i+1} - x_i| as symbols (0 where |slope| <= eps, else its sign), over eps in {0} and 1000
// values log-spaced over [1e-5, 1e15] (flacco's grid). `ic.h_max`: the largest entropy H(eps) of
// consecutive unequal symbol pairs (base 6); `ic.eps_s`: log10 of the smallest eps with
// H < 0.05 (settling sensitivity); `ic.eps_max`: log10 of the median eps where H is largest;
// `ic.m0`: the partial information content at eps = 0; `ic.eps_ratio`: log10 of the largest eps
// whose partial information content is above half of m0.
std::vector<LandscapeFeature> InformationContentFeatures(const LandscapeSample& sample,
                                                         std::uint64_t seed);

// Nearest-better clustering (flacco's nbc; Kerschke et al., EVOLVE 2015): for every point but
// the best, the distance to its nearest neighbour (nn) and to its nearest better point (nb):
// `nbc.nn_nb.sd_ratio` (sd(nn) / sd(nb)), `nbc.nn_nb.mean_ratio`, `nbc.nn_nb.cor`,
// `nbc.dist_ratio.coeff_var` (coefficient of variation of nn / nb) and `nbc.nb_fitness.cor`
// (correlation of how many points have a point as their nearest better with its y).
std::vector<LandscapeFeature> NearestBetterFeatures(const LandscapeSample& sample);

// Fitness-distance correlation (Jones & Forrest, ICGA 1995) against the best sample, which
// flacco does not compute: `fdc.cor_best`, Pearson's r of y and the distance to the point of
// smallest y (1 on a sphere around it; near 0 without global structure).
std::vector<LandscapeFeature> FitnessDistanceFeatures(const LandscapeSample& sample);

// Every feature above, in that order.
std::vector<LandscapeFeature> LandscapeFeatures(const LandscapeSample& sample, std::uint64_t seed);

}  // namespace gaitopt::results
