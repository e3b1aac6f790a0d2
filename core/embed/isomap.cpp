#include "core/embed/isomap.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "core/base/number_text.h"
#include "core/embed/geodesic.h"
#include "core/embed/mds.h"
#include "core/embed/neighbor_graph.h"

namespace manimo {

namespace {

// One-line description of what is wrong with the matrix, or "".
std::string check_distances(const Eigen::MatrixXd& d) {
  const Eigen::Index n = d.rows();
  if (d.cols() != n)
    return "ISOMAP needs a square distance matrix, got " + std::to_string(n) + " x " +
           std::to_string(d.cols());
  for (Eigen::Index j = 0; j < n; ++j)
    for (Eigen::Index i = j; i < n; ++i) {  // the lower triangle, checked against the upper
      const double v = d(i, j);
      auto at = [&] { return "(" + std::to_string(i) + ", " + std::to_string(j) + ")"; };
      if (!std::isfinite(v)) return "ISOMAP: distance " + at() + " is not finite";
      if (v < 0) return "ISOMAP: distance " + at() + " is negative (" + number_text(v) + ")";
      if (!std::isfinite(d(j, i)))
        return "ISOMAP: distance (" + std::to_string(j) + ", " + std::to_string(i) +
               ") is not finite";
      if (i == j && v != 0) return "ISOMAP: distance " + at() + " on the diagonal is not zero";
      if (std::abs(v - d(j, i)) > 1e-9 * std::max(1.0, std::abs(v)))
        return "ISOMAP: the distance matrix is not symmetric at " + at();
    }
  return "";
}
}  // namespace

double residual_variance(const Eigen::MatrixXd& geodesic, const Eigen::MatrixXd& coords) {
  const Eigen::Index n = geodesic.rows();
  // Pearson correlation accumulated in one pass, shifted by the first pair for stability.
  double sx = 0, sy = 0, sxx = 0, syy = 0, sxy = 0, x0 = 0, y0 = 0;
  long long count = 0;
  for (Eigen::Index j = 0; j < n; ++j)
    for (Eigen::Index i = j + 1; i < n; ++i) {
      double x = geodesic(i, j), y = (coords.row(i) - coords.row(j)).norm();
      if (count == 0) {
        x0 = x;
        y0 = y;
      }
      x -= x0;
      y -= y0;
      sx += x;
      sy += y;
      sxx += x * x;
      syy += y * y;
      sxy += x * y;
      ++count;
    }
  if (count < 2) return 1.0;
  const double c = static_cast<double>(count);
  const double vx = sxx - sx * sx / c, vy = syy - sy * sy / c, cov = sxy - sx * sy / c;
  if (!(vx > 0) || !(vy > 0)) return 1.0;
  const double r2 = std::min(1.0, cov * cov / (vx * vy));
  return 1.0 - r2;
}

Result<IsomapResult> isomap(const Eigen::MatrixXd& distances, const IsomapOptions& options) {
  const int n = static_cast<int>(distances.rows());
  if (options.dims < 1)
    return Error{"ISOMAP needs at least 1 dimension, got " + std::to_string(options.dims)};
  const int min_n = std::max(3, options.dims + 1);
  if (n < min_n)
    return Error{"ISOMAP in " + std::to_string(options.dims) + " dimensions needs at least " +
                 std::to_string(min_n) + " clips, got " + std::to_string(n)};
  if (options.neighbors < 0)
    return Error{"ISOMAP: the neighbour count must be positive, got " +
                 std::to_string(options.neighbors)};
  if (options.epsilon < 0 || !std::isfinite(options.epsilon))
    return Error{"ISOMAP: epsilon must be a positive distance, got " +
                 number_text(options.epsilon)};
  if (const std::string e = check_distances(distances); !e.empty()) return Error{e};
  if (distances.maxCoeff() <= 0)
    return Error{"ISOMAP: all " + std::to_string(n) +
                 " clips have identical features; nothing to embed"};

  IsomapResult r;
  NeighborGraph graph;
  if (options.epsilon > 0) {
    graph = epsilon_graph(distances, options.epsilon);
    r.epsilon_used = options.epsilon;
    r.components_at_start = connected_components(graph);
    if (r.components_at_start > 1)
      return Error{"ISOMAP: the epsilon graph (epsilon " + number_text(options.epsilon) + ") has " +
                   std::to_string(r.components_at_start) +
                   " connected components; use a larger epsilon or --neighbors"};
  } else {
    const int requested =
        options.neighbors > 0 ? std::min(options.neighbors, n - 1) : default_neighbor_count(n);
    if (options.neighbors == 0)
      r.notes.push_back("k = " + std::to_string(requested) + " neighbours (default for " +
                        std::to_string(n) + " samples)");
    else if (options.neighbors > n - 1)
      r.notes.push_back("k = " + std::to_string(options.neighbors) + " exceeds " +
                        std::to_string(n) +
                        " - 1 other samples; using k = " + std::to_string(requested));
    int k = requested;
    graph = knn_graph(distances, k);
    r.components_at_start = connected_components(graph);
    if (r.components_at_start > 1) {
      if (!options.raise_k_until_connected)
        return Error{"ISOMAP: the " + std::to_string(k) + "-nearest-neighbour graph has " +
                     std::to_string(r.components_at_start) +
                     " connected components; use a larger k"};
      // Connectivity only grows with k: double until connected (k = n - 1 always is), then
      // bisect for the smallest connecting k, so a badly split set costs O(log n) graphs.
      int bad = k, good = k;
      while (good < n - 1) {
        good = std::min(n - 1, 2 * good);
        if (connected_components(knn_graph(distances, good)) == 1) break;
        bad = good;
      }
      while (good - bad > 1) {
        const int mid = (bad + good) / 2;
        if (connected_components(knn_graph(distances, mid)) == 1)
          good = mid;
        else
          bad = mid;
      }
      k = good;
      graph = knn_graph(distances, k);
      r.notes.push_back("graph had " + std::to_string(r.components_at_start) + " components at k=" +
                        std::to_string(requested) + "; raised k to " + std::to_string(k));
    }
    r.neighbors_used = k;
  }

  r.geodesic = geodesic_distances(graph);
  auto mds = classical_mds(r.geodesic, options.dims, 5);
  if (!mds) return Error{"ISOMAP: " + mds.error()};
  r.coords = mds->coords;
  r.eigenvalues.assign(mds->eigenvalues.data(), mds->eigenvalues.data() + mds->eigenvalues.size());
  for (int k = 0; k < options.dims; ++k)
    if (!(r.eigenvalues[k] > 0))
      r.notes.push_back("eigenvalue " + std::to_string(k + 1) + " is " +
                        number_text(r.eigenvalues[k]) + " (not positive): coordinate " +
                        std::to_string(k + 1) + " is zero");

  const int max_d = std::min(5, static_cast<int>(mds->eigenvalues.size()));
  for (int d = 1; d <= max_d; ++d) {
    Eigen::MatrixXd y(n, d);
    for (int k = 0; k < d; ++k)
      y.col(k) = std::sqrt(std::max(mds->eigenvalues[k], 0.0)) * mds->eigenvectors.col(k);
    r.residual_variance.push_back(residual_variance(r.geodesic, y));
  }
  return r;
}

}  // namespace manimo
