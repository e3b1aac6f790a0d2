#include "core/space/space_coverage.h"

#include <algorithm>
#include <limits>

namespace manimo {

Coverage space_coverage(const Space& space, int grid) {
  Coverage c;
  c.threshold = space.max_spacing;
  if (space.dims() != 2 || space.clip_count() < 3 || grid < 2) return c;
  // The clips' convex hull (Andrew's monotone chain), counter-clockwise.
  std::vector<Eigen::Vector2d> p;
  for (int i = 0; i < space.clip_count(); ++i) p.push_back(space.coords.row(i).transpose());
  std::sort(p.begin(), p.end(), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  auto cross = [](const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x();
  };
  std::vector<Eigen::Vector2d> hull(2 * p.size());
  size_t k = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], p[i]) <= 0) --k;
    hull[k++] = p[i];
  }
  for (size_t i = p.size() - 1, t = k + 1; i-- > 0;) {
    while (k >= t && cross(hull[k - 2], hull[k - 1], p[i]) <= 0) --k;
    hull[k++] = p[i];
  }
  hull.resize(k - 1);
  const Eigen::Vector2d lo = space.coords.topRows(space.clip_count()).colwise().minCoeff();
  const Eigen::Vector2d hi = space.coords.topRows(space.clip_count()).colwise().maxCoeff();
  const double t2 = c.threshold * c.threshold;
  for (int gy = 0; gy < grid; ++gy)
    for (int gx = 0; gx < grid; ++gx) {
      const Eigen::Vector2d q(lo.x() + (hi.x() - lo.x()) * gx / (grid - 1),
                              lo.y() + (hi.y() - lo.y()) * gy / (grid - 1));
      bool inside = true;
      for (size_t i = 0; i < hull.size() && inside; ++i)
        inside = cross(hull[i], hull[(i + 1) % hull.size()], q) >= 0;
      if (!inside) continue;
      ++c.grid_points;
      double best = std::numeric_limits<double>::infinity();
      for (int s = 0; s < space.sample_count() && best > t2; ++s)
        best = std::min(best, (space.coords.row(s).transpose() - q).squaredNorm());
      if (best > t2) ++c.uncovered;
    }
  return c;
}

}  // namespace manimo
