// A clip: a skeleton, a frame time and, per frame, every joint's local rotation
// (unit quaternion) and local translation. Euler angles exist only at the BVH boundary.
#pragma once
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cassert>
#include <memory>
#include <vector>

#include "core/motion/skeleton.h"

namespace manimo {

// Valid when rotations.size() == translations.size() == frame_count * joint_count(),
// every quaternion has unit norm and frame_time_s > 0.
struct Motion {
  // The skeleton is immutable and shared: copies and blends of a motion (every sample of a
  // space) point at one skeleton instead of copying its joint names. A default or moved-from
  // motion has the empty skeleton.
  const Skeleton& skeleton() const { return skeleton_ ? *skeleton_ : *empty_skeleton(); }
  const SharedSkeleton& shared_skeleton() const { return skeleton_ ? skeleton_ : empty_skeleton(); }
  void set_skeleton(SharedSkeleton skeleton) { skeleton_ = std::move(skeleton); }
  void set_skeleton(Skeleton skeleton) { set_skeleton(share_skeleton(std::move(skeleton))); }

  double frame_time_s = 1.0 / 30.0;
  int frame_count = 0;
  // Frame-major: element [frame * joint_count + joint].
  std::vector<Eigen::Quaterniond> rotations;
  // Local translation of each joint: its position channels where it has them, otherwise
  // its rest OFFSET (so forward kinematics needs no special cases).
  std::vector<Eigen::Vector3d> translations;

  int joint_count() const { return skeleton().joint_count(); }
  double fps() const { return 1.0 / frame_time_s; }
  double duration_s() const { return frame_count * frame_time_s; }

  Eigen::Quaterniond& rotation(int frame, int joint) { return rotations[index(frame, joint)]; }
  const Eigen::Quaterniond& rotation(int frame, int joint) const {
    return rotations[index(frame, joint)];
  }
  Eigen::Vector3d& translation(int frame, int joint) { return translations[index(frame, joint)]; }
  const Eigen::Vector3d& translation(int frame, int joint) const {
    return translations[index(frame, joint)];
  }

 private:
  // Indexed access is checked in debug builds (an out-of-range frame or joint is a bug).
  size_t index(int frame, int joint) const {
    assert(frame >= 0 && joint >= 0 && joint < joint_count());
    const size_t i = static_cast<size_t>(frame) * joint_count() + joint;
    assert(i < rotations.size() && i < translations.size());
    return i;
  }
  SharedSkeleton skeleton_;
};

// A motion of `frames` frames in the rest pose (identity rotations, rest offsets).
Motion make_rest_motion(SharedSkeleton skeleton, int frames, double frame_time_s);
inline Motion make_rest_motion(const Skeleton& skeleton, int frames, double frame_time_s) {
  return make_rest_motion(share_skeleton(skeleton), frames, frame_time_s);
}

}  // namespace manimo
