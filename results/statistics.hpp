// Rank statistics for comparing optimizers: Mann-Whitney U, Holm correction, Vargha-Delaney A12.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace gaitopt::results {

// A two-sided Mann-Whitney U test of samples a and b.
struct MannWhitney {
  // U of sample a: the number of pairs (a_i, b_j) with a_i > b_j, ties counting one half.
  double u = 0;
  // Two-sided p-value: exact (the permutation distribution of U) when there are no ties and
  // both samples have at most 50 values, else the normal approximation with tie and continuity
  // corrections (as R's wilcox.test and SciPy's mannwhitneyu).
  double p = 1;
  bool exact = false;
};

// Preconditions: both samples non-empty; values may be +-inf (ranked at the ends), not NaN.
MannWhitney MannWhitneyU(const std::vector<double>& a, const std::vector<double>& b);

// Holm's step-down adjustment of p-values (same order as the input).
std::vector<double> HolmAdjust(const std::vector<double>& p);

// The smallest two-sided p-value MannWhitneyU can give for samples of sizes m and n (two
// samples that do not overlap): 2 / C(m + n, m) when exact.
double SmallestAttainableP(int m, int n);

// When no pair of `optimizers` optimizers, `seeds` runs each, can differ significantly after
// Holm correction at level alpha (the smallest attainable p times the number of pairs is not
// below alpha), a one-line warning naming the smallest number of seeds with which one could;
// nullopt otherwise (and for fewer than two optimizers).
std::optional<std::string> SignificanceWarning(int optimizers, int seeds, double alpha = 0.05);

// Vargha-Delaney A12: P(a > b) + P(a = b) / 2 for a random pair; 0.5 means no effect.
double VarghaDelaneyA12(const std::vector<double>& a, const std::vector<double>& b);

// Magnitude label of A12 (Vargha & Delaney 2000): negligible, small, medium, large.
const char* A12Magnitude(double a12);

// Median and the 25th/75th percentiles (linear interpolation, as numpy's default).
double Quantile(std::vector<double> v, double q);

}  // namespace gaitopt::results
