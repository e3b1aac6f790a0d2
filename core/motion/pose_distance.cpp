#include "core/motion/pose_distance.h"

#include <cmath>

namespace manimo {

std::vector<double> pose_joint_weights(const Skeleton& skeleton, int body_root) {
  std::vector<double> w(skeleton.joint_count(), 0.0);
  for (int j = 0; j < skeleton.joint_count(); ++j) {
    int depth_below = 0;
    int p = j;
    while (p >= 0 && p != body_root) {
      p = skeleton.joints[p].parent;
      ++depth_below;
    }
    if (p == body_root && depth_below > 0) w[j] = 1.0 / depth_below;
  }
  return w;
}

std::vector<Eigen::Quaterniond> hemisphere_references(const Motion& motion, int frame) {
  std::vector<Eigen::Quaterniond> refs(motion.joint_count());
  for (int j = 0; j < motion.joint_count(); ++j) refs[j] = motion.rotation(frame, j);
  return refs;
}

PoseTrack make_pose_track(const Motion& motion, const std::vector<double>& weights,
                          const std::vector<Eigen::Quaterniond>& references, int begin, int end) {
  std::vector<int> joints;
  for (int j = 0; j < motion.joint_count(); ++j)
    if (weights[j] > 0) joints.push_back(j);
  PoseTrack track;
  track.frames.resize(4 * static_cast<Eigen::Index>(joints.size()), std::max(0, end - begin));
  for (int f = begin; f < end; ++f) {
    for (size_t k = 0; k < joints.size(); ++k) {
      const int j = joints[k];
      Eigen::Vector4d q = motion.rotation(f, j).coeffs();
      if (q.dot(references[j].coeffs()) < 0) q = -q;
      track.frames.block<4, 1>(4 * static_cast<Eigen::Index>(k), f - begin) =
          std::sqrt(weights[j]) * q;
    }
  }
  return track;
}

double pose_distance_sq(const PoseTrack& a, int frame_a, const PoseTrack& b, int frame_b) {
  return (a.frames.col(frame_a) - b.frames.col(frame_b)).squaredNorm();
}

Eigen::MatrixXd pose_distance_matrix_sq(const PoseTrack& a, const PoseTrack& b) {
  const Eigen::VectorXd na = a.frames.colwise().squaredNorm().transpose();
  const Eigen::VectorXd nb = b.frames.colwise().squaredNorm().transpose();
  Eigen::MatrixXd d = -2.0 * (a.frames.transpose() * b.frames);
  d.colwise() += na;
  d.rowwise() += nb.transpose();
  return d.cwiseMax(0.0);  // rounding can make tiny distances negative
}

Eigen::MatrixXd pose_distance_matrix(const PoseTrack& a, const PoseTrack& b) {
  Eigen::MatrixXd d(a.frames.cols(), b.frames.cols());
  for (Eigen::Index j = 0; j < b.frames.cols(); ++j)
    for (Eigen::Index i = 0; i < a.frames.cols(); ++i)
      d(i, j) = (a.frames.col(i) - b.frames.col(j)).norm();
  return d;
}

PoseTrack resample_track_uniform(const PoseTrack& track, int samples, bool cyclic) {
  PoseTrack out;
  const int n = track.frame_count();
  out.frames.resize(track.frames.rows(), samples);
  for (int s = 0; s < samples; ++s) {
    const double u = cyclic ? double(s) * n / samples
                            : (samples > 1 ? double(s) * (n - 1) / (samples - 1) : 0.0);
    const int i0 = std::min(n - 1, static_cast<int>(std::floor(u)));
    const int i1 = cyclic ? (i0 + 1) % n : std::min(n - 1, i0 + 1);
    const double t = u - i0;
    out.frames.col(s) = (1 - t) * track.frames.col(i0) + t * track.frames.col(i1);
  }
  return out;
}

}  // namespace manimo
