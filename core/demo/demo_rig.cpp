#include "core/demo/demo_rig.h"

#include <algorithm>
#include <cmath>

#include "core/motion/kinematics.h"
#include "core/motion/two_bone_ik.h"

namespace manimo {

namespace dj = demo_joint;

namespace {
struct Limb {
  int upper, lower, end;
  double upper_cm, lower_cm;
};

Limb leg(Side side) {
  const DemoBody b;
  return side == Side::left
             ? Limb{dj::left_thigh, dj::left_shin, dj::left_foot, b.thigh_cm, b.shin_cm}
             : Limb{dj::right_thigh, dj::right_shin, dj::right_foot, b.thigh_cm, b.shin_cm};
}

Limb arm(Side side) {
  const DemoBody b;
  return side == Side::left ? Limb{dj::left_upper_arm, dj::left_forearm, dj::left_hand,
                                   b.upper_arm_cm, b.forearm_cm}
                            : Limb{dj::right_upper_arm, dj::right_forearm, dj::right_hand,
                                   b.upper_arm_cm, b.forearm_cm};
}

// Slack so that a chain never locks straight (a straight chain has no stable bend plane).
constexpr double kReachSlack = 0.995;
}  // namespace

void set_root_pose(Motion& m, int frame, const Eigen::Vector3d& position_cm,
                   const Eigen::Quaterniond& rotation) {
  m.translation(frame, dj::hips) = position_cm;
  m.rotation(frame, dj::hips) = rotation.normalized();
}

Eigen::Vector3d hip_position(const Motion& m, int frame, Side side) {
  const Limb l = leg(side);
  return m.translation(frame, dj::hips) +
         m.rotation(frame, dj::hips) * m.skeleton().joints[l.upper].offset;
}

Eigen::Vector3d shoulder_position(const Motion& m, int frame, Side side) {
  return forward_kinematics(m, frame).positions[arm(side).upper];
}

bool pose_leg(Motion& m, int frame, Side side, const Eigen::Vector3d& ankle_cm,
              const Eigen::Quaterniond& foot_world, const Eigen::Vector3d& knee_pole) {
  const Limb l = leg(side);
  const Eigen::Quaterniond pelvis = m.rotation(frame, dj::hips);
  const TwoBoneIkSolution s = solve_two_bone_ik(hip_position(m, frame, side), l.upper_cm,
                                                l.lower_cm, ankle_cm, knee_pole, +1);
  m.rotation(frame, l.upper) = (pelvis.conjugate() * s.upper_world).normalized();
  m.rotation(frame, l.lower) = (s.upper_world.conjugate() * s.lower_world).normalized();
  m.rotation(frame, l.end) = (s.lower_world.conjugate() * foot_world).normalized();
  return s.reached;
}

bool pose_arm(Motion& m, int frame, Side side, const Eigen::Vector3d& wrist_cm,
              const Eigen::Vector3d& elbow_pole) {
  const Limb l = arm(side);
  const WorldPose pose = forward_kinematics(m, frame);
  const Eigen::Quaterniond chest = pose.orientations[dj::chest];
  const TwoBoneIkSolution s =
      solve_two_bone_ik(pose.positions[l.upper], l.upper_cm, l.lower_cm, wrist_cm, elbow_pole, -1);
  m.rotation(frame, l.upper) = (chest.conjugate() * s.upper_world).normalized();
  m.rotation(frame, l.lower) = (s.upper_world.conjugate() * s.lower_world).normalized();
  return s.reached;
}

double max_root_height_for_ankle(const Eigen::Vector3d& root_xz_cm,
                                 const Eigen::Quaterniond& root_rotation, Side side,
                                 const Eigen::Vector3d& ankle_cm) {
  const Limb l = leg(side);
  const Eigen::Vector3d hip_offset = root_rotation * demo_skeleton().joints[l.upper].offset;
  const double reach = kReachSlack * (l.upper_cm + l.lower_cm);
  const double dx = root_xz_cm.x() + hip_offset.x() - ankle_cm.x();
  const double dz = root_xz_cm.z() + hip_offset.z() - ankle_cm.z();
  const double horizontal2 = dx * dx + dz * dz;
  const double vertical = std::sqrt(std::max(0.0, reach * reach - horizontal2));
  return ankle_cm.y() - hip_offset.y() + vertical;
}

std::vector<double> smooth_under_cap(const std::vector<double>& cap, int radius) {
  const int n = static_cast<int>(cap.size());
  auto at = [n](const std::vector<double>& v, int i) { return v[std::clamp(i, 0, n - 1)]; };
  std::vector<double> eroded(n), a(n), b(n);
  for (int i = 0; i < n; ++i) {
    double lo = cap[i];
    for (int k = -2 * radius; k <= 2 * radius; ++k) lo = std::min(lo, at(cap, i + k));
    eroded[i] = lo;
  }
  // Near the ends the clamped window repeats the end value, which was itself eroded over a
  // window containing the end frame, so the bound still holds there.
  auto blur = [&](const std::vector<double>& in, std::vector<double>& out) {
    for (int i = 0; i < n; ++i) {
      double sum = 0;
      for (int k = -radius; k <= radius; ++k) sum += at(in, i + k);
      out[i] = sum / (2 * radius + 1);
    }
  };
  blur(eroded, a);
  blur(a, b);
  return b;
}

double ease_in_out(double u) {
  u = std::clamp(u, 0.0, 1.0);
  return u * u * (3 - 2 * u);
}

double ease_in_out_quintic(double u) {
  u = std::clamp(u, 0.0, 1.0);
  return u * u * u * (u * (6 * u - 15) + 10);
}

}  // namespace manimo
