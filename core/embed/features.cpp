#include "core/embed/features.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "core/base/huge_pages.h"
#include "core/base/parallel_for.h"
#include "core/motion/rotation.h"

namespace manimo {

std::vector<double> joint_weights(const Skeleton& skeleton, int body_root) {
  std::vector<double> w(skeleton.joint_count(), 0.0);
  if (body_root < 0 || body_root >= skeleton.joint_count()) return w;
  const int root_depth = skeleton.depth(body_root);
  for (int j = 0; j < skeleton.joint_count(); ++j) {
    if (!skeleton.joints[j].has_rotation_channels()) continue;
    int p = skeleton.joints[j].parent;
    while (p >= 0 && p != body_root) p = skeleton.joints[p].parent;
    if (p != body_root) continue;  // not below the body root
    w[j] = 1.0 / (skeleton.depth(j) - root_depth);
  }
  return w;
}

int FeatureBasis::feature_size(int frames) const {
  int active = 0;
  for (double w : weights) active += w > 0;
  return 3 * active * frames;
}

FeatureBasis feature_basis(const std::vector<const Motion*>& motions, std::vector<double> weights) {
  FeatureBasis basis;
  const int joints = static_cast<int>(weights.size());
  basis.weights = std::move(weights);
  basis.reference.assign(joints, Eigen::Quaterniond::Identity());
  for (int j = 0; j < joints; ++j) {
    if (basis.weights[j] <= 0) continue;
    Eigen::Matrix4d m = Eigen::Matrix4d::Zero();
    for (const Motion* motion : motions) {
      if (j >= motion->joint_count()) continue;
      for (int f = 0; f < motion->frame_count; ++f) {
        const Eigen::Vector4d q = motion->rotation(f, j).coeffs();
        m += q * q.transpose();
      }
    }
    if (m.trace() <= 0) continue;
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> eig(m);  // 4 x 4: eigenvalues ascending
    const Eigen::Vector4d v = eig.eigenvectors().col(3);
    basis.reference[j] = Eigen::Quaterniond(v[3], v[0], v[1], v[2]).normalized();
  }
  return basis;
}

FeatureBasis feature_basis(const PreparedSet& set) {
  std::vector<const Motion*> motions;
  for (const auto& c : set.clips) motions.push_back(&c.motion);
  return feature_basis(motions, joint_weights(set.skeleton, set.body_root));
}

Eigen::VectorXd motion_feature(const Motion& motion, const FeatureBasis& basis) {
  const int joints = std::min<int>(motion.joint_count(), static_cast<int>(basis.weights.size()));
  Eigen::VectorXd out(basis.feature_size(motion.frame_count));
  out.setZero();
  if (motion.frame_count == 0) return out;
  const double inv_frames = 1.0 / motion.frame_count;
  Eigen::Index k = 0;
  for (int f = 0; f < motion.frame_count; ++f) {
    for (int j = 0; j < static_cast<int>(basis.weights.size()); ++j) {
      if (basis.weights[j] <= 0) continue;
      if (j < joints) {
        const Eigen::Quaterniond rel = basis.reference[j].conjugate() * motion.rotation(f, j);
        out.segment<3>(k) = std::sqrt(basis.weights[j] * inv_frames) * quat_log(rel);
      }
      k += 3;
    }
  }
  return out;
}

Eigen::MatrixXd feature_columns(const std::vector<const Motion*>& motions,
                                const FeatureBasis& basis, CancelFlag cancel) {
  if (motions.empty()) return Eigen::MatrixXd(0, 0);
  const int size = basis.feature_size(motions.front()->frame_count);
  const Eigen::Index n = static_cast<Eigen::Index>(motions.size());
  // Huge pages: 10,000 samples make 100 MB and more, whose 4 KB page faults cost more than
  // the features.
  Eigen::MatrixXd by_column(size, n);
  advise_huge_pages(by_column.data(), sizeof(double) * by_column.size());
  parallel_for(
      static_cast<int>(n),
      [&](int i) {
        if (cancel_requested(cancel)) return;
        const Eigen::VectorXd f = motion_feature(*motions[i], basis);
        const Eigen::Index m = std::min<Eigen::Index>(f.size(), size);
        by_column.col(i).head(m) = f.head(m);
        by_column.col(i).tail(size - m).setZero();
      },
      n >= 256 ? default_thread_count() : 1);  // threads pay only for many motions
  if (cancel_requested(cancel)) by_column.setZero();
  return by_column;
}

Eigen::MatrixXd feature_matrix(const std::vector<const Motion*>& motions, const FeatureBasis& basis,
                               CancelFlag cancel) {
  if (motions.empty()) return Eigen::MatrixXd(0, 0);
  // Filled a motion a column, then turned: writing rows of a column-major matrix touches a
  // cache line per element.
  const Eigen::MatrixXd by_column = feature_columns(motions, basis, cancel);
  Eigen::MatrixXd rows(by_column.cols(), by_column.rows());
  advise_huge_pages(rows.data(), sizeof(double) * rows.size());
  rows = by_column.transpose();
  return rows;
}

std::vector<const Motion*> motion_pointers(const std::vector<Motion>& motions) {
  std::vector<const Motion*> pointers;
  for (const auto& m : motions) pointers.push_back(&m);
  return pointers;
}

Eigen::MatrixXd feature_matrix(const PreparedSet& set) {
  std::vector<const Motion*> motions;
  for (const auto& c : set.clips) motions.push_back(&c.motion);
  return feature_matrix(motions, feature_basis(set));
}

Eigen::MatrixXd feature_matrix(const PreparedSet& set, const std::vector<double>& weights) {
  std::vector<const Motion*> motions;
  for (const auto& c : set.clips) motions.push_back(&c.motion);
  return feature_matrix(motions, feature_basis(motions, weights));
}

Eigen::VectorXd motion_feature(const Motion& motion, const std::vector<double>& weights) {
  FeatureBasis basis;
  basis.weights = weights;
  basis.reference.assign(weights.size(), Eigen::Quaterniond::Identity());
  return motion_feature(motion, basis);
}

Eigen::MatrixXd pairwise_distances(const Eigen::MatrixXd& rows, CancelFlag cancel) {
  const Eigen::Index n = rows.rows();
  Eigen::MatrixXd g(n, n);
  if (n == 0) return g;
  const Eigen::VectorXd sq = rows.rowwise().squaredNorm();

  // Lower-triangle tiles of the Gram matrix, one GEMM each, shared among the threads.
  constexpr Eigen::Index kTile = 256;
  const Eigen::Index tiles = (n + kTile - 1) / kTile;
  std::vector<std::pair<Eigen::Index, Eigen::Index>> tasks;
  for (Eigen::Index bi = 0; bi < tiles; ++bi)
    for (Eigen::Index bj = 0; bj <= bi; ++bj) tasks.emplace_back(bi, bj);
  parallel_for(static_cast<int>(tasks.size()), [&](int t) {
    if (cancel_requested(cancel)) return;
    const Eigen::Index i0 = tasks[t].first * kTile, j0 = tasks[t].second * kTile;
    const Eigen::Index ni = std::min(kTile, n - i0), nj = std::min(kTile, n - j0);
    g.block(i0, j0, ni, nj).noalias() =
        rows.middleRows(i0, ni) * rows.middleRows(j0, nj).transpose();
  });

  if (cancel_requested(cancel)) return g;
  // In place: read the lower triangle, write the distance to both triangles. The upper
  // entry written at (j, i) is never read again.
  for (Eigen::Index j = 0; j < n; ++j) {
    for (Eigen::Index i = j + 1; i < n; ++i) {
      const double scale = sq[i] + sq[j];
      double d2 = scale - 2.0 * g(i, j);
      // Cancellation: when the pair is close relative to its norms, the Gram formula loses
      // digits, so recompute those few pairs directly.
      if (d2 < 1e-6 * scale) d2 = (rows.row(i) - rows.row(j)).squaredNorm();
      const double d = std::sqrt(std::max(d2, 0.0));
      g(i, j) = d;
      g(j, i) = d;
    }
    g(j, j) = 0.0;
  }
  return g;
}

Eigen::VectorXd distances_to_rows(const Eigen::MatrixXd& rows, const Eigen::VectorXd& feature) {
  Eigen::VectorXd d(rows.rows());
  for (Eigen::Index i = 0; i < rows.rows(); ++i) d[i] = (rows.row(i).transpose() - feature).norm();
  return d;
}

}  // namespace manimo
