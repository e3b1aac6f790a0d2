#include "core/space/space_coverage.h"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <limits>
#include <nanoflann.hpp>
#include <string>

#include "core/motion/motion_blend.h"
#include "core/space/effector_blend.h"
#include "core/space/sample_replay.h"
#include "core/space/space_limits.h"
#include "core/space/synthesis.h"

namespace manimo {

namespace {

// The points of a grid x grid lattice over the clips' bounding box that lie inside the clips'
// convex hull (2-D spaces with at least 3 clips; otherwise none).
std::vector<Eigen::Vector2d> hull_grid(const Space& space, int grid) {
  std::vector<Eigen::Vector2d> inside_points;
  if (space.dims() != 2 || space.clip_count() < 3 || grid < 2) return inside_points;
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
  for (int gy = 0; gy < grid; ++gy)
    for (int gx = 0; gx < grid; ++gx) {
      const Eigen::Vector2d q(lo.x() + (hi.x() - lo.x()) * gx / (grid - 1),
                              lo.y() + (hi.y() - lo.y()) * gy / (grid - 1));
      bool inside = true;
      for (size_t i = 0; i < hull.size() && inside; ++i)
        inside = cross(hull[i], hull[(i + 1) % hull.size()], q) >= 0;
      if (inside) inside_points.push_back(q);
    }
  return inside_points;
}

using CoordTree = nanoflann::KDTreeEigenMatrixAdaptor<Eigen::MatrixXd>;

// Each point's nearest sample: its index (near) and squared distance (d2). A k-d tree finds
// it (a scan of every sample per grid point cost 0.3 s of a 10,000-sample build); the
// distance is then recomputed as a scan computes it, so the threshold tests below decide as
// the scan did.
void nearest_samples_of(const Eigen::MatrixXd& coords, const std::vector<Eigen::Vector2d>& points,
                        std::vector<double>& d2, std::vector<int>& near) {
  d2.assign(points.size(), std::numeric_limits<double>::infinity());
  near.assign(points.size(), -1);
  if (coords.rows() == 0 || points.empty()) return;
  const CoordTree tree(2, std::cref(coords), 10);
  for (size_t g = 0; g < points.size(); ++g) {
    Eigen::Index index = 0;
    double dist_sq = 0;
    tree.query(points[g].data(), 1, &index, &dist_sq);
    near[g] = static_cast<int>(index);
    d2[g] = (coords.row(index).transpose() - points[g]).squaredNorm();
  }
}

}  // namespace

Coverage space_coverage(const Space& space, int grid) {
  Coverage c;
  c.threshold = space.max_spacing;
  const double t2 = c.threshold * c.threshold;
  const std::vector<Eigen::Vector2d> points = hull_grid(space, grid);
  std::vector<double> d2;
  std::vector<int> near;
  nearest_samples_of(space.coords, points, d2, near);
  c.grid_points = static_cast<int>(points.size());
  for (double e : d2)
    if (e > t2) ++c.uncovered;
  return c;
}

int fill_coverage_holes(Space& space, int neighbors, int grid, int max_added) {
  const std::vector<Eigen::Vector2d> points = hull_grid(space, grid);
  if (points.empty() || space.sample_count() == 0) return 0;
  const int before = space.sample_count();
  // Per grid point: the nearest sample and its squared distance, updated as samples come.
  std::vector<double> d2;
  std::vector<int> near;
  nearest_samples_of(space.coords, points, d2, near);
  auto account = [&](int s) {
    const Eigen::Vector2d p = space.coords.row(s).transpose();
    for (size_t g = 0; g < points.size(); ++g) {
      const double e = (points[g] - p).squaredNorm();
      if (e < d2[g]) d2[g] = e, near[g] = s;
    }
  };
  std::vector<int> idx;
  std::vector<double> dist;
  for (int round = 0; round < 8; ++round) {
    const double threshold = space.max_spacing;
    if (!(threshold > 0)) break;
    const double t2 = threshold * threshold;
    while (space.sample_count() - before < max_added) {
      size_t hole = points.size();
      for (size_t g = 0; g < points.size(); ++g)
        if (d2[g] > t2 && (hole == points.size() || d2[g] < d2[hole])) hole = g;
      if (hole == points.size()) break;
      const Eigen::Vector2d from = space.coords.row(near[hole]).transpose();
      const Eigen::Vector2d to = points[hole];
      const Eigen::Vector2d at = from + (to - from) * (0.99 * threshold / std::sqrt(d2[hole]));
      nearest_samples(space.coords, at, neighbors, idx, dist);
      const std::vector<double> w = interpolation_weights(dist);
      SampleRecipe recipe;
      for (size_t i = 0; i < idx.size(); ++i)
        if (w[i] > 0.0) {
          recipe.sources.push_back(idx[i]);
          recipe.weights.push_back(w[i]);
        }
      replay_samples(space, recipe.sources);  // a space built with its samples on demand
      Motion m;
      blend_space_samples(space, recipe.sources, recipe.weights, m);
      space.samples.push_back(std::move(m));
      if (!space.pending.empty()) space.pending.push_back(false);
      space.recipes.push_back(std::move(recipe));
      const Eigen::Index row = space.coords.rows();
      space.coords.conservativeResize(row + 1, Eigen::NoChange);
      space.coords.row(row) = at.transpose();
      space.resample_coords.conservativeResize(row + 1, Eigen::NoChange);
      space.resample_coords.row(row) = at.transpose();
      account(static_cast<int>(row));
    }
    space.max_spacing = max_nearest_spacing(space.coords);
    if (space_coverage(space, grid).uncovered == 0) break;
  }
  space.placed_samples += space.sample_count() - before;
  return space.sample_count() - before;
}

void fill_hull_holes(Space& s) {
  const Coverage holes = space_coverage(s);
  if (holes.uncovered == 0) return;
  const int room = static_cast<int>(
      std::max<std::int64_t>(0, static_cast<std::int64_t>(kMaxSpaceSamples) - s.sample_count()));
  const int added =
      fill_coverage_holes(s, 4, 200, std::min(room, 4 * std::max(1, s.parameters.samples)));
  const Coverage left = space_coverage(s);
  char share[96];
  std::snprintf(share, sizeof share, "%.2f %% of a 200 x 200 grid over the clips' hull",
                100.0 * holes.fraction());
  std::string note = "dense set: " + std::string(share) +
                     " was farther than the outside threshold from every sample; added " +
                     std::to_string(added) + " samples there";
  if (left.uncovered > 0) {
    std::snprintf(share, sizeof share, "%.1f %%", 100.0 * left.fraction());
    note += " (" + std::string(share) + " still uncovered: synthesis there is flagged outside)";
  }
  s.notes.push_back(note);
}

}  // namespace manimo
