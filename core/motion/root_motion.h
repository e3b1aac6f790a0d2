// The body root's track in a form that blends: per frame, the horizontal step and the
// heading change expressed in the body's own heading frame, plus the height and the body
// root's orientation with the heading taken out. Clips walking in different world
// directions have the same representation, so a weighted average of several clips' root
// motions is a sensible root motion, which integrate_root_motion() turns back into world
// positions and rotations.
//
// Conventions (Y up): heading h_f = heading_of(world orientation of the body root in frame f,
// forward_local) (core/prep/common_frame.h); H(h) = rotation by h about +Y.
//   step_xz[f]  = (x, z) of H(-h_{f-1}) * (p_f - p_{f-1}) horizontal,   step_xz[0] = 0
//   turn_rad[f] = h_f - h_{f-1} wrapped to (-pi, pi],                    turn_rad[0] = 0
//   height[f]   = p_f.y
//   tilt[f]     = H(-h_f) * world orientation_f   (what is left after removing the heading)
//
// Also the world-space root quantities the editor's 3D view shows: one cycle's displacement
// (to carry a looping motion forward) and the per-frame tracks drawn as trails.
#pragma once
#include <Eigen/Geometry>
#include <vector>

#include "core/motion/motion.h"

namespace manimo {

// Valid when all per-frame vectors have the same length (the clip's frame count).
struct RootMotion {
  Eigen::Vector2d start_xz = Eigen::Vector2d::Zero();  // world (x, z) of frame 0
  double start_heading_rad = 0.0;                      // h_0
  std::vector<Eigen::Vector2d> step_xz;
  std::vector<double> turn_rad;
  std::vector<double> height;
  std::vector<Eigen::Quaterniond> tilt;

  int frame_count() const { return static_cast<int>(height.size()); }
};

RootMotion root_motion_of(const Motion& motion, int body_root,
                          const Eigen::Vector3d& forward_local);

// Writes the body root's local rotation and translation of every frame of `motion` from
// `root` (same frame count). Joints above the body root must be static (as preprocessing
// guarantees); their transform is taken from frame 0.
// Rotations are made sign-continuous from frame to frame.
void integrate_root_motion(const RootMotion& root, int body_root, Motion& motion);

// One cycle's horizontal (y = 0) world displacement of `joint` in a cyclic motion: last frame
// minus first plus one more frame's step (last minus the one before), since the cycle's
// first frame follows its last one frame later. Zero for fewer than 2 frames or a joint
// out of range.
Eigen::Vector3d cycle_displacement(const Motion& motion, int joint);

// Per-frame world positions drawn as trails, from one forward-kinematics pass: the body
// root on the ground (its y set to 0) and the wrist (its End Site when it has one). Each
// has frame_count points; `wrist` is empty when no wrist joint is given (-1).
struct RootWristTracks {
  std::vector<Eigen::Vector3d> root_ground;
  std::vector<Eigen::Vector3d> wrist;
};
RootWristTracks root_wrist_tracks(const Motion& motion, int body_root, int wrist_joint);

// Per joint: whether its local translation changes over the motion (by more than 1e-6 cm),
// i.e. it floats relative to its parent, like the body root carrying the clip's
// translation. A joint with position channels that hold a constant offset (every joint of
// the Bandai clips has six channels) does not float: it is attached by a bone.
std::vector<bool> translating_joints(const Motion& motion);

}  // namespace manimo
