#include "core/embed/large_isomap.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "core/base/parallel_for.h"
#include "core/embed/isomap_graph.h"
#include "core/embed/landmark_isomap.h"
#include "core/embed/projected_neighbors.h"

namespace manimo {

namespace {

constexpr Eigen::Index kTile = 128;  // rows per Gram tile: 128 x n doubles (10 MB at n = 10000)

// Calls fn(i, d2) for every row i with d2 its squared distances to all rows (d2[i] = 0),
// a tile of rows at a time, tiles shared among the threads. The Gram form loses digits for
// pairs close relative to their norms; those are recomputed directly (as pairwise_distances).
template <class Fn>
void for_each_row_distances(const Eigen::MatrixXd& rows, CancelFlag cancel, Fn&& fn) {
  const Eigen::Index n = rows.rows();
  const Eigen::VectorXd sq = rows.rowwise().squaredNorm();
  const int tiles = static_cast<int>((n + kTile - 1) / kTile);
  parallel_for(tiles, [&](int t) {
    if (cancel_requested(cancel)) return;
    const Eigen::Index i0 = t * kTile, ni = std::min(kTile, n - i0);
    const Eigen::MatrixXd g = rows.middleRows(i0, ni) * rows.transpose();  // ni x n
    Eigen::VectorXd d2(n);
    for (Eigen::Index a = 0; a < ni; ++a) {
      const Eigen::Index i = i0 + a;
      for (Eigen::Index j = 0; j < n; ++j) {
        const double scale = sq[i] + sq[j];
        double v = scale - 2.0 * g(a, j);
        if (v < 1e-6 * scale) v = (rows.row(i) - rows.row(j)).squaredNorm();
        d2[j] = std::max(v, 0.0);
      }
      d2[i] = 0.0;
      fn(static_cast<int>(i), d2);
    }
  });
}

// 1 - R^2 between geodesic and embedded distances over the pairs (landmark, other point),
// for the first d coordinates, d = 1..coords.cols() (isomap.h's definition on this subset).
std::vector<double> landmark_residual_variances(const Eigen::MatrixXd& landmark_geodesic,
                                                const std::vector<int>& landmarks,
                                                const Eigen::MatrixXd& coords) {
  const int dims = static_cast<int>(coords.cols());
  const Eigen::Index n = coords.rows();
  // One pass for every d: point by point (a column of the M x n geodesics is contiguous),
  // the landmarks' coordinates side by side, and the embedded distance grown a dimension at
  // a time. Shifted sums (by the first pair) for stability, as residual_variances does.
  const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> lm_coords =
      coords(landmarks, Eigen::all);
  struct Sums {
    double sx = 0, sy = 0, sxx = 0, syy = 0, sxy = 0, y0 = 0;
  };
  std::vector<Sums> sums(static_cast<size_t>(dims));
  std::vector<double> yj(static_cast<size_t>(dims));
  double x0 = 0;
  long long count = 0;
  for (Eigen::Index j = 0; j < n; ++j) {
    for (int a = 0; a < dims; ++a) yj[a] = coords(j, a);
    const double* g = landmark_geodesic.col(j).data();
    for (size_t l = 0; l < landmarks.size(); ++l) {
      if (landmarks[l] == j) continue;
      const double* yl = lm_coords.row(static_cast<Eigen::Index>(l)).data();
      if (count == 0) x0 = g[l];
      const double x = g[l] - x0;
      double squared = 0;
      for (int a = 0; a < dims; ++a) {
        const double diff = yj[a] - yl[a];
        squared += diff * diff;
        Sums& s = sums[a];
        if (count == 0) s.y0 = std::sqrt(squared);
        const double y = std::sqrt(squared) - s.y0;
        s.sx += x, s.sy += y, s.sxx += x * x, s.syy += y * y, s.sxy += x * y;
      }
      ++count;
    }
  }
  std::vector<double> out;
  const double c = static_cast<double>(count);
  for (const Sums& s : sums) {
    const double vx = s.sxx - s.sx * s.sx / c, vy = s.syy - s.sy * s.sy / c,
                 cxy = s.sxy - s.sx * s.sy / c;
    out.push_back(vx > 0 && vy > 0 ? 1.0 - cxy * cxy / (vx * vy) : 1.0);
  }
  return out;
}

}  // namespace

namespace {

// The all-pairs forms, from Gram tiles.
std::vector<std::vector<int>> nearest_rows_by_tiles(const Eigen::MatrixXd& rows, int k,
                                                    CancelFlag cancel) {
  const int n = static_cast<int>(rows.rows());
  std::vector<std::vector<int>> lists(n);
  if (n < 2) return lists;
  k = std::clamp(k, 1, n - 1);
  for_each_row_distances(rows, cancel, [&](int i, const Eigen::VectorXd& d2) {
    std::vector<std::pair<double, int>> c;
    c.reserve(n - 1);
    for (int j = 0; j < n; ++j)
      if (j != i) c.emplace_back(d2[j], j);
    std::nth_element(c.begin(), c.begin() + (k - 1), c.end());
    std::sort(c.begin(), c.begin() + k);
    std::vector<int>& out = lists[i];
    for (int m = 0; m < k; ++m) out.push_back(c[m].second);
  });
  if (cancel_requested(cancel)) return {};
  return lists;
}

std::vector<std::vector<int>> rows_within_by_tiles(const Eigen::MatrixXd& rows, double epsilon,
                                                   CancelFlag cancel) {
  const int n = static_cast<int>(rows.rows());
  std::vector<std::vector<int>> lists(n);
  const double e2 = epsilon * epsilon;
  for_each_row_distances(rows, cancel, [&](int i, const Eigen::VectorXd& d2) {
    for (int j = 0; j < n; ++j)
      if (j != i && d2[j] <= e2) lists[i].push_back(j);
  });
  if (cancel_requested(cancel)) return {};
  return lists;
}

}  // namespace

std::vector<std::vector<int>> nearest_rows(const Eigen::MatrixXd& rows, int k, CancelFlag cancel) {
  const int n = static_cast<int>(rows.rows());
  if (n >= 2 && projection_may_pay(rows.rows(), rows.cols()))
    if (const RowProjection p = projected_neighbors_plan(rows.transpose()); p.basis.cols() > 0)
      return nearest_rows_projected(p, std::clamp(k, 1, n - 1), cancel);
  return nearest_rows_by_tiles(rows, k, cancel);
}

std::vector<std::vector<int>> rows_within(const Eigen::MatrixXd& rows, double epsilon,
                                          CancelFlag cancel) {
  if (projection_may_pay(rows.rows(), rows.cols()))
    if (const RowProjection p = projected_neighbors_plan(rows.transpose()); p.basis.cols() > 0)
      return rows_within_projected(p, epsilon, cancel);
  return rows_within_by_tiles(rows, epsilon, cancel);
}

NeighborGraph graph_of_column_lists(const Eigen::MatrixXd& by_column,
                                    const std::vector<std::vector<int>>& lists, int k,
                                    const std::vector<std::vector<double>>* squared) {
  std::vector<std::vector<int>> firsts(lists.size());
  for (size_t i = 0; i < lists.size(); ++i)
    firsts[i].assign(lists[i].begin(),
                     lists[i].begin() + std::min<size_t>(lists[i].size(), static_cast<size_t>(k)));
  // An edge's weight is the same number from either end: taken from whichever list holds it.
  auto known = [&](int from, int to, double& out) {
    if (!squared) return false;
    const std::vector<int>& l = firsts[from];
    const auto at = std::find(l.begin(), l.end(), to);
    if (at == l.end()) return false;
    out = std::sqrt((*squared)[from][at - l.begin()]);
    return true;
  };
  return graph_from_lists(firsts, [&](int lo, int hi) {
    double w = 0;
    if (known(lo, hi, w) || known(hi, lo, w)) return w;
    return (by_column.col(lo) - by_column.col(hi)).norm();
  });
}

NeighborGraph graph_of_row_lists(const Eigen::MatrixXd& rows,
                                 const std::vector<std::vector<int>>& lists, int k) {
  // Rows as columns: a column-major n x D matrix strides a row by n, a cache miss per element.
  return graph_of_column_lists(rows.transpose(), lists, k);
}

Result<IsomapGraph> isomap_graph_of_columns(const RowProjection& plan,
                                            const IsomapOptions& options) {
  const int n = static_cast<int>(plan.by_column.cols());
  // Through the projection when it has a basis, cheap enough to redo when k is raised;
  // otherwise from all-pairs tiles, long enough for k four times over so that raising k rarely
  // needs another pass over the rows.
  const bool projected = plan.basis.cols() > 0;
  // The all-pairs tiles read rows: turned back only when no projection pays.
  const Eigen::MatrixXd rows =
      projected ? Eigen::MatrixXd() : Eigen::MatrixXd(plan.by_column.transpose());
  std::vector<std::vector<int>> lists;
  std::vector<std::vector<double>> squared;  // of the projected lists
  auto graph_of = [&](const std::vector<std::vector<int>>& l, int k,
                      const std::vector<std::vector<double>>* sq = nullptr) {
    return graph_of_column_lists(plan.by_column, l, k, sq);  // exact distances, contiguous rows
  };
  auto knn = [&](int k) {
    if (projected) {
      lists = nearest_rows_projected(plan, std::min(n - 1, k), options.cancel, &squared);
      return lists.empty() ? NeighborGraph{} : graph_of(lists, k, &squared);
    } else if (lists.empty() || static_cast<int>(lists[0].size()) < k)
      lists = nearest_rows_by_tiles(rows, std::min(n - 1, 4 * k), options.cancel);
    return lists.empty() ? NeighborGraph{} : graph_of(lists, k);
  };
  return isomap_graph(n, options, knn, [&] {
    return graph_of(projected ? rows_within_projected(plan, options.epsilon, options.cancel)
                              : rows_within_by_tiles(rows, options.epsilon, options.cancel),
                    n);
  });
}

Result<IsomapResult> landmark_isomap_of_rows(const Eigen::MatrixXd& rows,
                                             const IsomapOptions& options, int landmarks) {
  return landmark_isomap_of_columns(rows.transpose(), options, landmarks);
}

Result<IsomapResult> landmark_isomap_of_columns(Eigen::MatrixXd by_column,
                                                const IsomapOptions& options, int landmarks) {
  const int n = static_cast<int>(by_column.cols());
  if (options.dims < 1)
    return Error{"ISOMAP needs at least 1 dimension, got " + std::to_string(options.dims)};
  const int min_n = std::max(3, options.dims + 1);
  if (n < min_n)
    return Error{"ISOMAP in " + std::to_string(options.dims) + " dimensions needs at least " +
                 std::to_string(min_n) + " samples, got " + std::to_string(n)};
  if (!by_column.allFinite()) return Error{"ISOMAP: the features are not finite"};
  IsomapResult r;
  // Rows near a low-dimensional subspace (dense samples: blends of a few clips) get their
  // lists through a projection (projected_neighbors.h).
  const RowProjection plan = projected_neighbors_plan(std::move(by_column));
  auto chosen = isomap_graph_of_columns(plan, options);
  if (!chosen) return Error{chosen.error()};
  const NeighborGraph& graph = chosen->graph;
  record_graph_choice(*chosen, r);
  if (cancel_requested(options.cancel)) return Error{kCancelledError};
  // Up to 5 dimensions for the residual variances when the landmarks have them (as exact
  // ISOMAP reports d = 1..5); the first `dims` principal axes are the coordinates.
  const int wanted = std::max(options.dims, std::min(5, n - 1));
  auto lm = landmark_isomap(graph, landmarks, wanted);
  if (!lm && wanted > options.dims) lm = landmark_isomap(graph, landmarks, options.dims);
  if (!lm) return Error{"ISOMAP: " + lm.error()};
  if (cancel_requested(options.cancel)) return Error{kCancelledError};
  r.coords = lm->coords.leftCols(options.dims);
  r.eigenvalues.assign(lm->eigenvalues.data(),
                       lm->eigenvalues.data() + std::min<Eigen::Index>(lm->eigenvalues.size(), 5));
  r.residual_variance =
      landmark_residual_variances(lm->landmark_geodesic, lm->landmarks, lm->coords);
  r.notes.push_back("landmark ISOMAP with " + std::to_string(lm->landmarks.size()) +
                    " landmarks (exact ISOMAP of " + std::to_string(n) +
                    " samples would hold two n x n matrices, " +
                    std::to_string(static_cast<long long>(16.0 * n * n / (1 << 20))) + " MiB)");
  r.timings.geodesic_s = lm->geodesic_s;
  r.timings.mds_s = lm->mds_s;
  return r;
}

}  // namespace manimo
