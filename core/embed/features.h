// The semantic feature of a preprocessed clip (paper section 2): its non-root joint
// rotations over the L frames as rotation logs, scaled by per-joint weights so that plain
// Euclidean distance between feature vectors is the joint-weighted pose distance.
//
// The pose distance between two clips A and B of L frames each is
//
//   d(A, B)^2 = (1 / L) * sum_f sum_j w_j * | log(r_j^-1 qA_fj) - log(r_j^-1 qB_fj) |^2
//
// with qX_fj the local rotation of joint j in frame f, log the rotation logarithm (axis *
// angle in radians, core/motion/rotation.h quat_log), r_j the joint's reference rotation (the
// chordal mean of that joint's rotations over the whole set, see FeatureBasis) and w_j the
// joint weight below. Logs are taken relative to r_j because real skeletons keep some joints
// near 180 degrees from identity (Bandai's UpperLeg sits at 157-180 degrees), where the plain
// log flips sign; relative to the set's mean the angles stay small and the log is
// continuous. d is in radians: the RMS over frames of the weighted joint angle differences.
//
// Joint weights decrease with depth below the body root:
//
//   w_j = 1 / (depth(j) - depth(body_root))   for joints strictly below the body root that
//                                             have rotation channels,
//   w_j = 0                                   for the body root, the joints above it, the
//                                             joints beside it, and joints without rotations.
//
// (Bandai: Spine, UpperLeg 1; Chest, LowerLeg 1/2; Neck, Shoulder, Foot 1/3; ... Hand 1/6.)
// The body root's own rotation (heading and tilt) is left out, as in the paper: heading is
// root motion, handled by preprocessing; pelvis tilt relative to the spine and legs shows in
// their rotations. `manimo embed --print-weights` prints the weights.
#pragma once
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "core/base/progress.h"
#include "core/motion/motion.h"
#include "core/prep/preprocess.h"

namespace manimo {

// Per-joint weights, decreasing with depth below the body root; 0 for the root and above.
std::vector<double> joint_weights(const Skeleton& skeleton, int body_root);

// What turns a motion into a feature vector. Valid when both vectors have one entry per
// joint of the motions it is applied to. Compute it once per set of source clips and use
// the same basis for every motion compared in one space (source clips, dense samples,
// out-of-sample clips), so that all features share one reference.
struct FeatureBasis {
  std::vector<double> weights;                // per joint, from joint_weights()
  std::vector<Eigen::Quaterniond> reference;  // per joint: features are log(reference^-1 * q)
  int feature_size(int frames) const;         // length of motion_feature() for `frames` frames
};

// Reference = per joint, the chordal mean (principal eigenvector of sum q q^T, so the sign of
// each q does not matter) of the joint's rotations over all frames of all motions.
FeatureBasis feature_basis(const std::vector<const Motion*>& motions, std::vector<double> weights);
// The basis of a prepared set: joint_weights(set.skeleton, set.body_root) and the set's clips.
FeatureBasis feature_basis(const PreparedSet& set);

// Feature vector of one motion (all its frames): for every frame, every joint with w_j > 0
// in joint order, the 3 components of sqrt(w_j / frames) * log(r_j^-1 q).
Eigen::VectorXd motion_feature(const Motion& motion, const FeatureBasis& basis);

// One row per clip, with feature_basis(set).
Eigen::MatrixXd feature_matrix(const PreparedSet& set);
// One row per motion, with the given basis (e.g. the source clips' basis for dense samples).
// All motions must have the same frame count.
Eigen::MatrixXd feature_matrix(const std::vector<const Motion*>& motions, const FeatureBasis& basis,
                               CancelFlag cancel = nullptr);
// The same turned: one column per motion (D x n, each motion's feature contiguous), for
// callers that only need direct distances between motions (core/embed/projected_neighbors.h).
Eigen::MatrixXd feature_columns(const std::vector<const Motion*>& motions,
                                const FeatureBasis& basis, CancelFlag cancel = nullptr);
// Pointers to every motion of a vector (for the two functions above; no by-value overloads,
// because a braced list of two pointers would silently convert to a vector<Motion> range).
std::vector<const Motion*> motion_pointers(const std::vector<Motion>& motions);

// Older forms. feature_matrix(set, weights) uses feature_basis(set's clips, weights).
Eigen::MatrixXd feature_matrix(const PreparedSet& set, const std::vector<double>& weights);
// Logs relative to the identity: only right for skeletons whose joints stay well away from
// 180 degrees, and not comparable with the basis forms. Use motion_feature(motion, basis).
[[deprecated(
    "use motion_feature(motion, FeatureBasis): features need the set's reference")]] Eigen::VectorXd
motion_feature(const Motion& motion, const std::vector<double>& weights);

// Pairwise Euclidean distances between rows (n x n, symmetric, zero diagonal, >= 0). Uses the
// Gram matrix (blocked GEMM on up to 2 threads); pairs that are close relative to their norms
// are recomputed directly, so near-duplicate rows keep accurate small distances. With `cancel`
// set the remaining tiles are skipped (the matrix is then incomplete: the caller checks).
Eigen::MatrixXd pairwise_distances(const Eigen::MatrixXd& rows, CancelFlag cancel = nullptr);
// Distances from one feature vector to every row (for out-of-sample projection).
Eigen::VectorXd distances_to_rows(const Eigen::MatrixXd& rows, const Eigen::VectorXd& feature);

}  // namespace manimo
