#include "core/embed/landmark_isomap.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <string>

#include "core/base/huge_pages.h"
#include "core/embed/geodesic.h"
#include "core/embed/top_eigenpairs.h"

namespace manimo {

namespace {
double seconds_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

// Sign rule shared with classical MDS: each column's largest-magnitude entry positive.
void fix_signs(Eigen::MatrixXd& m) {
  for (Eigen::Index k = 0; k < m.cols(); ++k) {
    Eigen::Index at = 0;
    m.col(k).cwiseAbs().maxCoeff(&at);
    if (m(at, k) < 0) m.col(k) *= -1.0;
  }
}
}  // namespace

Result<LandmarkIsomapResult> landmark_isomap(const NeighborGraph& graph, int landmark_count,
                                             int dims) {
  const int n = graph.node_count;
  if (dims < 1) return Error{"landmark ISOMAP needs at least 1 dimension"};
  if (n < dims + 1)
    return Error{"landmark ISOMAP in " + std::to_string(dims) + " dimensions needs at least " +
                 std::to_string(dims + 1) + " points, got " + std::to_string(n)};
  const int m = std::clamp(landmark_count, dims + 1, n);
  const auto t0 = std::chrono::steady_clock::now();

  LandmarkIsomapResult r;
  // The searches run on a breadth-first numbering (about 1.4x faster on samples in random
  // order, the same numbers), and each reuses the earlier landmarks' rows (kept there as
  // columns); rows and the MaxMin choice stay in the caller's numbering.
  const RenumberedGraph local = breadth_first_renumbered(graph);
  Eigen::MatrixXd local_rows(n, m);
  advise_huge_pages(local_rows.data(), sizeof(double) * local_rows.size());
  std::vector<const double*> known(n, nullptr);
  Eigen::VectorXd nearest = Eigen::VectorXd::Constant(n, std::numeric_limits<double>::infinity());
  Eigen::VectorXd row(n);
  int next = 0;
  for (int l = 0; l < m; ++l) {
    r.landmarks.push_back(next);
    const int source = local.position[next];
    local_rows.col(l) = geodesic_row_reusing(local.graph, source, known);
    known[source] = local_rows.col(l).data();
    const double* local_row = local_rows.col(l).data();
    for (int p = 0; p < n; ++p) row[local.order[p]] = local_row[p];
    if (l == 0 && !row.allFinite())
      return Error{"landmark ISOMAP: the neighbour graph is not connected; use a larger k"};
    nearest = nearest.cwiseMin(row);
    nearest.maxCoeff(&next);  // MaxMin: the point farthest from every landmark so far
  }
  r.landmark_geodesic.resize(m, n);  // M x n in the caller's numbering
  advise_huge_pages(r.landmark_geodesic.data(), sizeof(double) * r.landmark_geodesic.size());
  for (int p = 0; p < n; ++p)
    r.landmark_geodesic.col(local.order[p]) = local_rows.row(p).transpose();
  local_rows.resize(0, 0);
  r.geodesic_s = seconds_since(t0);
  const auto t1 = std::chrono::steady_clock::now();

  // Classical MDS of the landmarks: B = -1/2 J Delta J, Delta their squared geodesics.
  Eigen::MatrixXd delta(m, m);
  for (int a = 0; a < m; ++a)
    for (int b = 0; b < m; ++b) delta(a, b) = std::pow(r.landmark_geodesic(a, r.landmarks[b]), 2);
  delta = 0.5 * (delta + delta.transpose());  // the two directions may differ by rounding
  const Eigen::VectorXd mean = delta.colwise().mean().transpose();
  Eigen::MatrixXd b = delta;
  b.rowwise() -= mean.transpose();
  b.colwise() -= mean;
  b.array() = -0.5 * (b.array() + mean.mean());
  Eigen::MatrixXd vectors;  // the top `dims` eigenvectors, by column
  if (!top_eigenpairs(b, dims, r.eigenvalues, vectors))
    return Error{"landmark ISOMAP: the eigen-solver failed"};
  for (int k = 0; k < dims; ++k)
    if (!(r.eigenvalues[k] > 0))
      return Error{"landmark ISOMAP: only " + std::to_string(k) + " positive eigenvalues with " +
                   std::to_string(m) + " landmarks; use more landmarks"};

  // Triangulation: y(x) = -1/2 L# (delta_x - mean), L# row k = v_k / sqrt(lambda_k).
  Eigen::MatrixXd pinv(dims, m);
  for (int k = 0; k < dims; ++k)
    pinv.row(k) = vectors.col(k).transpose() / std::sqrt(r.eigenvalues[k]);
  Eigen::MatrixXd sq(m, n);  // M x n
  advise_huge_pages(sq.data(), sizeof(double) * sq.size());
  sq = r.landmark_geodesic.array().square().matrix();
  sq.colwise() -= mean;
  r.coords = (-0.5 * (pinv * sq)).transpose();  // n x dims

  // de Silva & Tenenbaum's last step: centre, and turn to the principal axes.
  r.coords.rowwise() -= r.coords.colwise().mean();
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> pca(r.coords.transpose() * r.coords);
  r.coords = r.coords * pca.eigenvectors().rowwise().reverse();
  fix_signs(r.coords);
  r.mds_s = seconds_since(t1);
  return r;
}

}  // namespace manimo
