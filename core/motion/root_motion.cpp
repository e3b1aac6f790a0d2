#include "core/motion/root_motion.h"

#include <cmath>

#include "core/motion/body_frame.h"
#include "core/motion/kinematics.h"

namespace manimo {

namespace {
constexpr double kPi = 3.14159265358979323846;

double wrap_pi(double a) {
  a = std::fmod(a + kPi, 2 * kPi);
  if (a <= 0) a += 2 * kPi;
  return a - kPi;
}

// H(h) applied to (x, 0, z), given c = cos h and s = sin h: x' = x c + z s, z' = -x s + z c.
Eigen::Vector2d rotate_xz(const Eigen::Vector2d& xz, double c, double s) {
  return {c * xz.x() + s * xz.y(), -s * xz.x() + c * xz.y()};
}
Eigen::Vector2d rotate_xz(const Eigen::Vector2d& xz, double heading_rad) {
  return rotate_xz(xz, std::cos(heading_rad), std::sin(heading_rad));
}
}  // namespace

RootMotion root_motion_of(const Motion& motion, int body_root,
                          const Eigen::Vector3d& forward_local) {
  RootMotion r;
  const int n = motion.frame_count;
  r.step_xz.assign(n, Eigen::Vector2d::Zero());
  r.turn_rad.assign(n, 0.0);
  r.height.resize(n);
  r.tilt.resize(n);
  const RigidTransform parent = parent_world_transform(motion, body_root);
  double prev_h = 0;
  Eigen::Vector2d prev_xz = Eigen::Vector2d::Zero();
  for (int f = 0; f < n; ++f) {
    const RigidTransform w = body_root_world(motion, body_root, parent, f);
    const double h = heading_of(w.rotation, forward_local);
    const Eigen::Vector2d xz(w.translation.x(), w.translation.z());
    if (f == 0) {
      r.start_xz = xz;
      r.start_heading_rad = h;
    } else {
      r.step_xz[f] = rotate_xz(xz - prev_xz, -prev_h);
      r.turn_rad[f] = wrap_pi(h - prev_h);
    }
    r.height[f] = w.translation.y();
    r.tilt[f] = (yaw_rotation(-h) * w.rotation).normalized();
    prev_h = h;
    prev_xz = xz;
  }
  return r;
}

void integrate_root_motion(const RootMotion& root, int body_root, Motion& motion) {
  const RigidTransform parent = parent_world_transform(motion, body_root);
  const Eigen::Quaterniond pinv = parent.rotation.conjugate();
  double h = root.start_heading_rad;
  Eigen::Vector2d xz = root.start_xz;
  double cos_h = 1.0, sin_h = 0.0;  // of the previous frame's heading
  for (int f = 0; f < root.frame_count() && f < motion.frame_count; ++f) {
    if (f > 0) {
      xz += rotate_xz(root.step_xz[f], cos_h, sin_h);
      h += root.turn_rad[f];
    }
    // One sine and cosine a frame, of the half heading (the yaw quaternion, as
    // yaw_rotation gives it); the next frame's step turns by the double-angle values.
    const double half_s = std::sin(0.5 * h), half_c = std::cos(0.5 * h);
    cos_h = half_c * half_c - half_s * half_s, sin_h = 2.0 * half_s * half_c;
    const Eigen::Quaterniond yaw(half_c, 0.0, half_s, 0.0);
    const Eigen::Quaterniond world_r = (yaw * root.tilt[f]).normalized();
    const Eigen::Vector3d world_t(xz.x(), root.height[f], xz.y());
    Eigen::Quaterniond local_r = (pinv * world_r).normalized();
    if (f > 0 && local_r.dot(motion.rotation(f - 1, body_root)) < 0)
      local_r.coeffs() = -local_r.coeffs();
    motion.rotation(f, body_root) = local_r;
    motion.translation(f, body_root) = pinv * (world_t - parent.translation);
  }
}

Eigen::Vector3d cycle_displacement(const Motion& m, int joint) {
  if (m.frame_count < 2 || joint < 0 || joint >= m.joint_count()) return Eigen::Vector3d::Zero();
  const Eigen::Vector3d first = forward_kinematics(m, 0).positions[joint];
  const Eigen::Vector3d last = forward_kinematics(m, m.frame_count - 1).positions[joint];
  const Eigen::Vector3d before = forward_kinematics(m, m.frame_count - 2).positions[joint];
  Eigen::Vector3d d = last - first + (last - before);
  d.y() = 0;
  return d;
}

RootWristTracks root_wrist_tracks(const Motion& m, int body_root, int wrist_joint) {
  RootWristTracks t;
  if (body_root < 0 || body_root >= m.joint_count()) return t;
  const int wrist = wrist_joint < m.joint_count() ? wrist_joint : -1;
  const bool end_site = wrist >= 0 && m.skeleton().joints[wrist].has_end_site;
  t.root_ground.reserve(m.frame_count);
  if (wrist >= 0) t.wrist.reserve(m.frame_count);
  WorldPose pose;
  for (int f = 0; f < m.frame_count; ++f) {
    forward_kinematics(m, f, pose);
    Eigen::Vector3d r = pose.positions[body_root];
    r.y() = 0;
    t.root_ground.push_back(r);
    if (wrist >= 0) t.wrist.push_back(end_site ? pose.end_sites[wrist] : pose.positions[wrist]);
  }
  return t;
}

std::vector<bool> translating_joints(const Motion& m) {
  std::vector<bool> out(static_cast<size_t>(m.joint_count()), false);
  for (int j = 0; j < m.joint_count(); ++j)
    for (int f = 1; f < m.frame_count && !out[j]; ++f)
      out[j] = (m.translation(f, j) - m.translation(0, j)).cwiseAbs().maxCoeff() > 1e-6;
  return out;
}

}  // namespace manimo
