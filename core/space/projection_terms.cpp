#include "core/space/projection_terms.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

#include "core/base/parallel_for.h"
#include "core/embed/features.h"
#include "core/space/space_projection.h"

namespace manimo {

namespace {

// Farthest-point order over the first `clips` samples, starting at sample 0: each next pivot
// is the clip farthest from the pivots so far; at most kMaxProjectionPivots.
template <class Distance>
std::vector<int> farthest_clip_pivots(int n, int clips, const Distance& distance) {
  std::vector<int> pivots;
  std::vector<double> nearest_pivot(clips, std::numeric_limits<double>::infinity());
  for (int next = 0;
       n > 0 && static_cast<int>(pivots.size()) < std::min(clips, kMaxProjectionPivots);) {
    pivots.push_back(next);
    int far = -1;
    for (int c = 0; c < clips; ++c) {
      nearest_pivot[c] = std::min(nearest_pivot[c], distance(next, c));
      if (std::find(pivots.begin(), pivots.end(), c) == pivots.end() &&
          (far < 0 || nearest_pivot[c] > nearest_pivot[far]))
        far = c;
    }
    if (far < 0) break;
    next = far;
  }
  return pivots;
}

}  // namespace

ProjectionPivots choose_projection_pivots(const Eigen::MatrixXd& features,
                                          const Eigen::MatrixXd& distances, int clip_count) {
  ProjectionPivots out;
  const int n = static_cast<int>(features.rows());
  const int clips = std::clamp(clip_count, 1, std::max(n, 1));
  out.pivots = farthest_clip_pivots(n, clips, [&](int a, int b) { return distances(a, b); });
  out.distances.resize(static_cast<Eigen::Index>(out.pivots.size()), n);
  for (size_t p = 0; p < out.pivots.size(); ++p)
    out.distances.row(static_cast<Eigen::Index>(p)) =
        distances_to_rows(features, features.row(out.pivots[p]).transpose()).transpose();
  return out;
}

ProjectionPivots choose_projection_pivots_of_columns(const Eigen::MatrixXd& by_column,
                                                     int clip_count) {
  ProjectionPivots out;
  const int n = static_cast<int>(by_column.cols());
  const int clips = std::clamp(clip_count, 1, std::max(n, 1));
  auto distance = [&](int a, int b) { return (by_column.col(a) - by_column.col(b)).norm(); };
  out.pivots = farthest_clip_pivots(n, clips, distance);
  // Pivot by pivot (rows of the result), each column read once per pivot, contiguously.
  out.distances.resize(static_cast<Eigen::Index>(out.pivots.size()), n);
  parallel_for(
      static_cast<int>(out.pivots.size()),
      [&](int p) {
        for (int i = 0; i < n; ++i) out.distances(p, i) = distance(out.pivots[p], i);
      },
      n >= 256 ? default_thread_count() : 1);
  return out;
}

ProjectionTerms make_projection_terms(const IsomapResult& iso, const Eigen::MatrixXd& distances,
                                      const Eigen::MatrixXd& coords, ProjectionPivots pivots) {
  return make_projection_terms(iso,
                               iso.epsilon_used > 0 ? epsilon_graph(distances, iso.epsilon_used)
                                                    : knn_graph(distances, iso.neighbors_used),
                               coords, std::move(pivots));
}

ProjectionTerms make_projection_terms(const IsomapResult& iso, NeighborGraph graph,
                                      const Eigen::MatrixXd& coords, ProjectionPivots pivots) {
  ProjectionTerms t;
  const int n = static_cast<int>(iso.coords.rows());
  t.samples = n;
  t.graph = std::move(graph);
  t.mean_sq_geodesic = iso.geodesic.array().square().colwise().mean().transpose();
  const Eigen::Index dims = iso.coords.cols();
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(n, dims);
  for (Eigen::Index k = 0; k < dims; ++k) {
    const double lambda =
        k < static_cast<Eigen::Index>(iso.eigenvalues.size()) ? iso.eigenvalues[k] : 0.0;
    if (lambda > 0) a.col(k) = iso.coords.col(k) / lambda;
  }
  Eigen::RowVectorXd from_mean, to_mean;
  Eigen::MatrixXd rotation;
  procrustes_fit(iso.coords, coords, from_mean, to_mean, rotation);
  t.axis_weights = a * rotation;
  t.offset = to_mean - from_mean * rotation;
  t.pivots = std::move(pivots.pivots);
  t.pivot_distances = std::move(pivots.distances);
  return t;
}

Status validate_projection_terms(const ProjectionTerms& t, int clip_count, int embedded, int dims) {
  if (t.samples != embedded)
    return Error{"projection terms for " + std::to_string(t.samples) + " samples, but " +
                 std::to_string(embedded) + " are embedded"};
  const NeighborGraph& g = t.graph;
  if (g.node_count != embedded || g.offsets.size() != static_cast<size_t>(embedded) + 1 ||
      g.targets.size() != g.weights.size() || g.offsets.front() != 0 ||
      g.offsets.back() != static_cast<int>(g.targets.size()))
    return Error{"a malformed projection graph"};
  for (int i = 0; i < embedded; ++i)
    if (g.offsets[i + 1] < g.offsets[i]) return Error{"a malformed projection graph"};
  for (size_t e = 0; e < g.targets.size(); ++e)
    if (g.targets[e] < 0 || g.targets[e] >= embedded || !(g.weights[e] >= 0) ||
        !std::isfinite(g.weights[e]))
      return Error{"a projection graph edge is out of range"};
  if (embedded > 1 && connected_components(g) != 1)
    return Error{"the projection graph is not connected"};
  if (t.mean_sq_geodesic.size() != embedded || !t.mean_sq_geodesic.allFinite())
    return Error{"bad projection geodesic means"};
  if (t.axis_weights.rows() != embedded || t.axis_weights.cols() != dims ||
      !t.axis_weights.allFinite() || t.offset.size() != dims || !t.offset.allFinite())
    return Error{"bad projection axes"};
  if (t.pivots.empty() || t.pivots.size() > static_cast<size_t>(kMaxProjectionPivots) ||
      t.pivot_distances.rows() != static_cast<Eigen::Index>(t.pivots.size()) ||
      t.pivot_distances.cols() != embedded)
    return Error{"bad projection pivots"};
  for (size_t p = 0; p < t.pivots.size(); ++p)
    if (t.pivots[p] < 0 || t.pivots[p] >= std::min(clip_count, embedded) ||
        std::count(t.pivots.begin(), t.pivots.end(), t.pivots[p]) != 1)
      return Error{"bad projection pivot " + std::to_string(t.pivots[p])};
  if (!t.pivot_distances.allFinite() || (t.pivot_distances.array() < 0).any())
    return Error{"bad projection pivot distances"};
  return ok_status();
}

}  // namespace manimo
