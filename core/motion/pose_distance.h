// Joint-weighted pose distance between frames, used to find gait periods, pick the medoid
// clip and drive dynamic time warping. The squared distance of two poses is
//   d^2 = sum_j w_j * |q_j - q'_j|^2
// over the joints below the body root, where every quaternion is first put in the hemisphere
// of a per-joint reference (q and -q are the same rotation). For unit quaternions
// |q - q'| = 2 sin(theta / 4) ~ theta / 2, theta the angle of the relative rotation.
// Weights: w_j = 1 / (depth of j below the body root); 0 for the body root and above (its
// rotation holds the heading, which is not part of the pose).
#pragma once
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "core/motion/motion.h"

namespace manimo {

std::vector<double> pose_joint_weights(const Skeleton& skeleton, int body_root);

// A hemisphere reference per joint: the joint's rotation in `frame` of `motion`.
std::vector<Eigen::Quaterniond> hemisphere_references(const Motion& motion, int frame);

// Frames [begin, end) of a motion as vectors: column f holds sqrt(w_j) * q_j (x, y, z, w) of
// every weighted joint, so Euclidean distance between columns is the pose distance.
// Valid when every column has the same joint layout (one skeleton, one weight vector).
struct PoseTrack {
  Eigen::MatrixXd frames;  // (4 * weighted joints) x frame count

  int frame_count() const { return static_cast<int>(frames.cols()); }
};

PoseTrack make_pose_track(const Motion& motion, const std::vector<double>& weights,
                          const std::vector<Eigen::Quaterniond>& references, int begin, int end);

double pose_distance_sq(const PoseTrack& a, int frame_a, const PoseTrack& b, int frame_b);

// All squared distances between the frames of a (rows) and of b (columns).
Eigen::MatrixXd pose_distance_matrix_sq(const PoseTrack& a, const PoseTrack& b);

// All distances (not squared) from frame differences, so equal poses are 0 to rounding
// (the squared matrix above subtracts norms: about 1e-7 of noise after the square root,
// which decides DTW paths through held poses).
Eigen::MatrixXd pose_distance_matrix(const PoseTrack& a, const PoseTrack& b);

// The track linearly resampled to `samples` columns spread over [0, frame_count - 1] (or,
// with `cyclic`, over [0, frame_count) wrapping to column 0). Used to compare clips of
// different lengths cheaply.
PoseTrack resample_track_uniform(const PoseTrack& track, int samples, bool cyclic);

}  // namespace manimo
