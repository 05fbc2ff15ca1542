// The exact 2-D hypervolume of a non-dominated set, kept incrementally: the archive a
// two-objective run's trace reports after every evaluation.
#pragma once

#include <cstddef>
#include <map>
#include <vector>

namespace gaitopt::results {

// A point of two costs, both minimized.
struct Costs2 {
  double f0 = 0, f1 = 0;
};

// The non-dominated points (both costs minimized) that strictly dominate a fixed reference point,
// sorted by f0 ascending (so f1 descending), with their exact hypervolume: the area of
// {q : some point p <= q componentwise, q < reference}. Insert is O(log n + k) for k points
// removed; Hypervolume() is O(1) (kept up to date by each insert).
class Front2D {
 public:
  explicit Front2D(Costs2 reference) : reference_(reference) {}
  // Takes p in when no point of the front weakly dominates it and it strictly dominates the
  // reference point (NaN never does), removing the points it dominates; true when it entered.
  bool Insert(Costs2 p);
  // Area dominated by the front and bounded by the reference point.
  double Hypervolume() const { return hypervolume_; }
  // The front, f0 ascending.
  std::vector<Costs2> Points() const;
  std::size_t Size() const { return front_.size(); }
  const Costs2& Reference() const { return reference_; }

 private:
  Costs2 reference_;
  std::map<double, double> front_;  // f0 -> f1, f1 strictly decreasing along the map
  double hypervolume_ = 0;
};

// The same hypervolume from scratch (O(n log n)): sort, filter the dominated, sum the slabs.
double Hypervolume2D(std::vector<Costs2> points, Costs2 reference);

// IGD+ (Ishibuchi, Masuda, Tanigaki & Nojima, EMO 2015) of `front` against a reference front:
// the mean over the reference points z of min over a in front of
// sqrt(max(a.f0 - z.f0, 0)^2 + max(a.f1 - z.f1, 0)^2), both costs minimized, in the costs' own
// units (no normalization). Weakly Pareto compliant, unlike IGD; 0 when front weakly dominates
// every reference point. O(|front| |reference|). NaN when either set is empty.
double IgdPlus2D(const std::vector<Costs2>& front, const std::vector<Costs2>& reference_front);

}  // namespace gaitopt::results
