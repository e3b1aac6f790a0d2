// Posing the demo skeleton from world-space goals, one frame at a time: the root, local
// rotations, and limbs solved with two-bone IK (an ankle or wrist placed at a world point).
// The generators (grab, walk, step-over) build their clips with these.
#pragma once
#include <Eigen/Geometry>
#include <cmath>
#include <vector>

#include "core/demo/demo_skeleton.h"
#include "core/motion/motion.h"

namespace manimo {

// Degrees, as the generators' tables are written, and rotations about the world axes.
constexpr double kDeg = M_PI / 180;
inline Eigen::Quaterniond rot_x(double deg) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(deg * kDeg, Eigen::Vector3d::UnitX()));
}
inline Eigen::Quaterniond rot_y(double deg) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(deg * kDeg, Eigen::Vector3d::UnitY()));
}
inline Eigen::Quaterniond rot_z(double deg) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(deg * kDeg, Eigen::Vector3d::UnitZ()));
}

void set_root_pose(Motion& m, int frame, const Eigen::Vector3d& position_cm,
                   const Eigen::Quaterniond& rotation);

// Places the ankle at `ankle_cm` (world) with the foot's world orientation `foot_world`; the
// knee bends toward `knee_pole` (a world direction). Needs the frame's root pose set.
// Returns false when the ankle was out of reach (the leg is stretched toward it instead).
bool pose_leg(Motion& m, int frame, Side side, const Eigen::Vector3d& ankle_cm,
              const Eigen::Quaterniond& foot_world, const Eigen::Vector3d& knee_pole);

// Places the wrist at `wrist_cm` (world); the elbow bends toward `elbow_pole` (world). The
// hand keeps its local rotation. Needs the root, spine and chest of the frame set.
bool pose_arm(Motion& m, int frame, Side side, const Eigen::Vector3d& wrist_cm,
              const Eigen::Vector3d& elbow_pole);

// World position of a limb's first joint (shoulder or hip) in the frame as posed so far.
Eigen::Vector3d shoulder_position(const Motion& m, int frame, Side side);
Eigen::Vector3d hip_position(const Motion& m, int frame, Side side);

// The highest root (hips) height at which a leg still reaches `ankle_cm` with a little
// slack, for a root at (x, ?, z) with the given rotation: the cap that makes the pelvis
// dip when the feet are far apart.
double max_root_height_for_ankle(const Eigen::Vector3d& root_xz_cm,
                                 const Eigen::Quaterniond& root_rotation, Side side,
                                 const Eigen::Vector3d& ankle_cm);

// A smooth curve that never exceeds `cap` (per frame): erode by 2*radius, then blur twice
// by radius. Each output value averages eroded values, each of which is below the cap at
// that frame, so the result stays under the cap while its corners are rounded.
std::vector<double> smooth_under_cap(const std::vector<double>& cap, int radius);

// Smooth 0 -> 1 ramps on [0, 1] (clamped outside): zero velocity (quintic: and acceleration)
// at both ends.
double ease_in_out(double u);
double ease_in_out_quintic(double u);

}  // namespace manimo
