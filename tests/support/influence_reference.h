// The O(n^2) influence-radius scan the editor's plot used before core/embed/influence_radii.h,
// kept verbatim (apart from taking plain (x, y) pairs) as the reference the k-d tree
// version must match bit for bit.
#pragma once
#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

namespace manimo::test {

inline std::vector<double> influence_radii_brute_force(
    const std::vector<std::pair<double, double>>& points) {
  const size_t n = points.size();
  std::vector<double> r(n, 0);
  for (size_t i = 0; i < n; ++i) {
    double best = std::numeric_limits<double>::infinity();
    for (size_t j = 0; j < n; ++j) {
      if (i == j) continue;
      const double dx = points[i].first - points[j].first, dy = points[i].second - points[j].second;
      best = std::min(best, dx * dx + dy * dy);
    }
    r[i] = std::isfinite(best) ? 0.5 * std::sqrt(best) : 0;
  }
  return r;
}

// How many entries differ at all (== on doubles: the same bits up to the sign of zero).
inline int count_different(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) return -1;
  int n = 0;
  for (size_t i = 0; i < a.size(); ++i) n += !(a[i] == b[i]);
  return n;
}

}  // namespace manimo::test
