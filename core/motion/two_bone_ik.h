// Analytic two-bone inverse kinematics (shoulder-elbow-wrist, hip-knee-ankle).
// The chain bends in one plane, like a hinge: the middle joint moves toward `pole`.
#pragma once
#include <Eigen/Geometry>

namespace manimo {

// A solved chain in world space. Segment frames follow the demo skeleton's convention: each
// bone points along its segment's local -Y, and both segments share the hinge axis as their
// local X (so the middle joint's local rotation is a pure X rotation).
struct TwoBoneIkSolution {
  Eigen::Vector3d mid = Eigen::Vector3d::Zero();  // elbow / knee
  Eigen::Vector3d end = Eigen::Vector3d::Zero();  // wrist / ankle
  Eigen::Quaterniond upper_world = Eigen::Quaterniond::Identity();
  Eigen::Quaterniond lower_world = Eigen::Quaterniond::Identity();
  bool reached = false;  // false when the target was out of reach (chain stretched toward it)
};

// root: the chain's first joint; upper_cm/lower_cm: the two bone lengths; pole: a direction
// the middle joint should bend toward (its component along root->target is ignored).
// hinge_sign flips the hinge axis so that a chain whose rest frame bends the other way
// (an elbow, which points backward while a knee points forward) keeps an untwisted frame:
// +1 for legs (knee toward local +Z), -1 for arms (elbow toward local -Z).
TwoBoneIkSolution solve_two_bone_ik(const Eigen::Vector3d& root, double upper_cm, double lower_cm,
                                    const Eigen::Vector3d& target, const Eigen::Vector3d& pole,
                                    double hinge_sign);

// The orientation whose local -Y is `bone_dir` and whose local X is `hinge` (both unit,
// perpendicular).
Eigen::Quaterniond segment_frame(const Eigen::Vector3d& bone_dir, const Eigen::Vector3d& hinge);

// Moves a two-bone chain's end (wrist, ankle) onto `goal` by turning only the two local
// rotations above it, keeping the plane the chain already bends in: the middle joint opens
// or closes about its own hinge until the root-end distance is the goal's (the law of
// cosines, as solve_two_bone_ik), then the upper bone swings by the smallest rotation that
// puts the end on the goal. Bone lengths and the end joint's own rotation stay; a small goal
// change gives a small rotation change, so a goal that moves smoothly gives a smooth motion.
// root, mid, end: world positions; above_world: world orientation of the root's parent
// (identity when it has none); root_world: the root's; root_local and mid_local: the two
// local rotations, updated in place. Returns false when the goal was out of reach (the
// chain is then stretched or folded toward it).
bool reach_keeping_bend(const Eigen::Vector3d& root, const Eigen::Vector3d& mid,
                        const Eigen::Vector3d& end, const Eigen::Quaterniond& above_world,
                        const Eigen::Quaterniond& root_world, const Eigen::Vector3d& goal,
                        Eigen::Quaterniond& root_local, Eigen::Quaterniond& mid_local);

}  // namespace manimo
