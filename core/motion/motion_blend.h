// Weighted blending of motions that share one skeleton and one frame count (paper eq. 5).
// Joint rotations: a sign-aligned, normalised weighted quaternion average per joint and
// per frame. The body root's trajectory is blended in the body's own frame (per-frame
// horizontal step and heading change, height and heading-free tilt: core/motion/root_motion.h)
// and then re-integrated, so clips that turn or drift differently blend without
// cancelling out. Joints above the body root must be static (preprocessing ensures it).
#pragma once
#include <Eigen/Geometry>
#include <vector>

#include "core/motion/motion.h"
#include "core/motion/root_motion.h"

namespace manimo {

// Which joint carries the body's translation and heading, and its forward axis in its own
// local frame (heading = yaw of world orientation * forward_local). Converts from a joint index.
struct BodyRoot {
  int joint = 0;
  Eigen::Vector3d forward_local = Eigen::Vector3d::UnitZ();
  BodyRoot(int joint_index = 0, const Eigen::Vector3d& forward = Eigen::Vector3d::UnitZ())
      : joint(joint_index), forward_local(forward) {}
};

// out = blend of motions[i] with weights[i] (normalised here; must not all be zero).
// All motions must have the skeleton and frame count of motions[0]; out takes their
// skeleton and frame time. A weight of exactly 1 (all others 0) copies that motion.
// `out` may be reused across calls to avoid allocations.
void blend_motions(const std::vector<const Motion*>& motions, const std::vector<double>& weights,
                   const BodyRoot& body, Motion& out);
Motion blend_motions(const std::vector<const Motion*>& motions, const std::vector<double>& weights,
                     const BodyRoot& body);
// The same with each source's root track given (tracks[i] = root_motion_of(*motions[i], body)),
// for callers that blend one motion into many (replaying a space's recipes): the same result.
void blend_motions(const std::vector<const Motion*>& motions, const std::vector<double>& weights,
                   const BodyRoot& body, Motion& out, const std::vector<const RootMotion*>& tracks);

// Sign-aligned, normalised weighted average of unit quaternions (aligned to the one with
// the largest weight); returns that quaternion if the sum degenerates.
Eigen::Quaterniond average_quaternions(const Eigen::Quaterniond* q, const double* w, int n);

}  // namespace manimo
