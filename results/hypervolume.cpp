#include "results/hypervolume.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>

namespace gaitopt::results {

bool Front2D::Insert(Costs2 p) {
  if (!(p.f0 < reference_.f0) || !(p.f1 < reference_.f1)) return false;  // also rejects NaN
  // The point with the largest f0 <= p.f0 has the smallest f1 among those: it alone can
  // weakly dominate p.
  auto right = front_.upper_bound(p.f0);
  double stair = reference_.f1;  // the front's height just left of p.f0 (r1 when none)
  if (right != front_.begin()) {
    const auto left = std::prev(right);
    if (left->second <= p.f1) return false;
    stair = left->second;
    if (left->first == p.f0) right = left;  // same f0, larger f1: dominated by p
  }
  // Remove the points p dominates (f0 >= p.f0, f1 >= p.f1; contiguous from `right`), adding
  // the area under the old staircase between p.f0 and the first point p does not dominate.
  double from = p.f0, added = 0;
  while (right != front_.end() && right->second >= p.f1) {
    added += (right->first - from) * (stair - p.f1);
    from = right->first;
    stair = right->second;
    right = front_.erase(right);
  }
  const double to = right == front_.end() ? reference_.f0 : right->first;
  added += (to - from) * (stair - p.f1);
  hypervolume_ += added;
  front_.emplace_hint(right, p.f0, p.f1);
  return true;
}

std::vector<Costs2> Front2D::Points() const {
  std::vector<Costs2> out;
  out.reserve(front_.size());
  for (const auto& [f0, f1] : front_) out.push_back({f0, f1});
  return out;
}

double Hypervolume2D(std::vector<Costs2> points, Costs2 reference) {
  std::sort(points.begin(), points.end(), [](const Costs2& a, const Costs2& b) {
    return a.f0 < b.f0 || (a.f0 == b.f0 && a.f1 < b.f1);
  });
  // Sweep f0 ascending; each point lowering the staircase adds the slab to its right.
  std::vector<Costs2> front;
  for (const Costs2& p : points) {
    if (!(p.f0 < reference.f0) || !(p.f1 < reference.f1)) continue;
    if (front.empty() || p.f1 < front.back().f1) front.push_back(p);
  }
  double volume = 0;
  for (size_t i = 0; i < front.size(); ++i) {
    const double next = i + 1 < front.size() ? front[i + 1].f0 : reference.f0;
    volume += (next - front[i].f0) * (reference.f1 - front[i].f1);
  }
  return volume;
}

double IgdPlus2D(const std::vector<Costs2>& front, const std::vector<Costs2>& reference_front) {
  if (front.empty() || reference_front.empty()) return std::nan("");
  double sum = 0;
  for (const Costs2& z : reference_front) {
    double nearest = std::numeric_limits<double>::infinity();
    for (const Costs2& a : front) {
      const double d0 = std::max(a.f0 - z.f0, 0.0), d1 = std::max(a.f1 - z.f1, 0.0);
      nearest = std::min(nearest, std::hypot(d0, d1));
    }
    sum += nearest;
  }
  return sum / static_cast<double>(reference_front.size());
}

}  // namespace gaitopt::results
