#include "core/embed/projected_neighbors.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <nanoflann.hpp>
#include <utility>

#include "core/base/huge_pages.h"
#include "core/base/parallel_for.h"
#include "core/embed/top_eigenpairs.h"

namespace manimo {

namespace {

constexpr int kMinRows = 1024;              // below this the all-pairs Gram form is quick anyway
constexpr int kMaxDirections = 32;          // KD-tree dimensions
constexpr int kSubsample = 512;             // rows the directions are estimated from
constexpr double kMinKeptVariance = 0.999;  // else the candidate sets grow towards n
// Rounding slack on the projected radius: the projected distance is computed in another
// order than the full one, so equal distances may differ in the last bits.
constexpr double kRadiusSlack = 1e-9;

using Tree = nanoflann::KDTreeEigenMatrixAdaptor<Eigen::MatrixXd>;
constexpr int kRowsPerTask = 64;

// Full squared distance of two rows, as a direct difference (of RowProjection::by_column).
double squared_distance(const Eigen::MatrixXd& by_column, int a, int b) {
  return (by_column.col(a) - by_column.col(b)).squaredNorm();
}

}  // namespace

bool projection_may_pay(Eigen::Index n, Eigen::Index d) {
  return n >= kMinRows && d > 2 * kMaxDirections;
}

RowProjection projected_neighbors_plan(Eigen::MatrixXd by_column) {
  RowProjection p;
  p.by_column = std::move(by_column);
  const Eigen::MatrixXd& cols = p.by_column;
  const Eigen::Index d = cols.rows(), n = cols.cols();
  if (!projection_may_pay(n, d)) return p;
  const Eigen::VectorXd mean = cols.rowwise().mean();
  const Eigen::Index m = std::min<Eigen::Index>(n, kSubsample);
  Eigen::MatrixXd sample(d, m);  // centred rows of an even subsample, as columns
  for (Eigen::Index s = 0; s < m; ++s) sample.col(s) = cols.col(s * n / m) - mean;
  const Eigen::MatrixXd gram = sample.transpose() * sample;
  // Only the top directions are wanted; the variance they keep is against the trace.
  const int r = static_cast<int>(std::min<Eigen::Index>(kMaxDirections, m - 1));
  Eigen::VectorXd values;
  Eigen::MatrixXd vectors;
  if (!top_eigenpairs(gram, r, values, vectors)) return p;
  values = values.cwiseMax(0.0);
  const double total = gram.trace();
  if (!(total > 0)) return p;
  double kept = 0;
  int used = 0;
  while (used < r && values[used] > 1e-12 * values[0]) kept += values[used++];
  p.kept_variance = kept / total;
  if (used == 0 || p.kept_variance < kMinKeptVariance) return p;
  // Directions in feature space: sample u / sqrt(lambda), made orthonormal once more (the
  // bound needs an orthonormal basis; rounding in the eigenvectors would break it slightly).
  Eigen::MatrixXd basis(d, used);
  for (int c = 0; c < used; ++c) basis.col(c) = sample * vectors.col(c) / std::sqrt(values[c]);
  const Eigen::HouseholderQR<Eigen::MatrixXd> qr(basis);
  p.basis = qr.householderQ() * Eigen::MatrixXd::Identity(d, used);
  // (row - mean) * basis without an n x D temporary of the centred rows. As basis^T cols:
  // Eigen packs the long side of cols^T basis into one n x 576 block (46 MB of page faults at
  // n = 10,000), while this way round its blocks stay under 1 MB.
  p.projected = (p.basis.transpose() * cols).transpose();
  p.projected.rowwise() -= mean.transpose() * p.basis;
  return p;
}

std::vector<std::vector<int>> nearest_rows_projected(const RowProjection& projection, int k,
                                                     CancelFlag cancel,
                                                     std::vector<std::vector<double>>* squared) {
  const int n = static_cast<int>(projection.by_column.cols());
  std::vector<std::vector<int>> lists(n);
  if (squared) squared->assign(static_cast<size_t>(n), {});
  if (n < 2) return lists;
  k = std::clamp(k, 1, n - 1);
  const Eigen::MatrixXd& points = projection.projected;
  const Tree tree(static_cast<size_t>(points.cols()), std::cref(points), 10);
  const Eigen::MatrixXd& by_column = projection.by_column;
  const int tasks = (n + kRowsPerTask - 1) / kRowsPerTask;
  parallel_for(tasks, [&](int t) {
    if (cancel_requested(cancel)) return;
    std::vector<Eigen::Index> index(k + 1);
    std::vector<double> dist_sq(k + 1);
    std::vector<std::pair<Eigen::Index, double>> within;
    std::vector<std::pair<double, int>> candidates;
    std::vector<std::pair<int, double>> known;  // the k hits' full squared distances
    Eigen::VectorXd query(points.cols());
    for (int i = t * kRowsPerTask; i < std::min(n, (t + 1) * kRowsPerTask); ++i) {
      query = points.row(i).transpose();
      nanoflann::KNNResultSet<double, Eigen::Index> hits(static_cast<size_t>(k + 1));
      hits.init(index.data(), dist_sq.data());
      tree.index->findNeighbors(hits, query.data(), nanoflann::SearchParams());
      // tau^2: the k-th smallest full distance among k rows nearest in the projection.
      double tau2 = 0;
      known.clear();
      for (size_t h = 0; h < hits.size() && static_cast<int>(known.size()) < k; ++h) {
        const int j = static_cast<int>(index[h]);
        if (j == i) continue;
        known.emplace_back(j, squared_distance(by_column, i, j));
        tau2 = std::max(tau2, known.back().second);
      }
      within.clear();
      tree.index->radiusSearch(query.data(), tau2 * (1 + kRadiusSlack) + 1e-300, within,
                               nanoflann::SearchParams(32, 0, false));
      candidates.clear();
      for (const auto& [jj, ignored] : within) {
        const int j = static_cast<int>(jj);
        if (j == i) continue;
        // The k hits are inside the ball too: their distances are known already.
        auto hit =
            std::find_if(known.begin(), known.end(), [j](const auto& e) { return e.first == j; });
        candidates.emplace_back(
            hit != known.end() ? hit->second : squared_distance(by_column, i, j), j);
      }
      const size_t keep = std::min<size_t>(static_cast<size_t>(k), candidates.size());
      std::partial_sort(candidates.begin(), candidates.begin() + keep, candidates.end());
      for (size_t c = 0; c < keep; ++c) lists[i].push_back(candidates[c].second);
      if (squared)
        for (size_t c = 0; c < keep; ++c) (*squared)[i].push_back(candidates[c].first);
    }
  });
  if (cancel_requested(cancel)) return {};
  return lists;
}

std::vector<std::vector<int>> rows_within_projected(const RowProjection& projection, double epsilon,
                                                    CancelFlag cancel) {
  const int n = static_cast<int>(projection.by_column.cols());
  std::vector<std::vector<int>> lists(n);
  const Eigen::MatrixXd& points = projection.projected;
  const Tree tree(static_cast<size_t>(points.cols()), std::cref(points), 10);
  const Eigen::MatrixXd& by_column = projection.by_column;
  const double e2 = epsilon * epsilon;
  const int tasks = (n + kRowsPerTask - 1) / kRowsPerTask;
  parallel_for(tasks, [&](int t) {
    if (cancel_requested(cancel)) return;
    std::vector<std::pair<Eigen::Index, double>> within;
    Eigen::VectorXd query(points.cols());
    for (int i = t * kRowsPerTask; i < std::min(n, (t + 1) * kRowsPerTask); ++i) {
      query = points.row(i).transpose();
      within.clear();
      tree.index->radiusSearch(query.data(), e2 * (1 + kRadiusSlack), within,
                               nanoflann::SearchParams(32, 0, false));
      for (const auto& [j, ignored] : within)
        if (j != i && squared_distance(by_column, i, static_cast<int>(j)) <= e2)
          lists[i].push_back(static_cast<int>(j));
      std::sort(lists[i].begin(), lists[i].end());
    }
  });
  if (cancel_requested(cancel)) return {};
  return lists;
}

}  // namespace manimo
