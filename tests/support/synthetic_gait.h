// Synthetic test motions for preprocessing: a small Bandai-like skeleton (a static root above
// a Hips joint with a tilted local frame) doing a sinusoidal walk with start/stop ramps, or a
// one-shot arm raise. Everything is analytic, so tests know the true period and phase.
#pragma once
#include <Eigen/Geometry>
#include <cmath>

#include "core/motion/motion.h"

namespace manimo::test {

constexpr double kPi = 3.14159265358979323846;

struct GaitParams {
  int frames = 240;
  double period_frames = 33.0;
  double heading_rad = 0.0;  // walking direction: (sin h, 0, cos h)
  Eigen::Vector2d start_xz{0, 0};
  double speed_per_frame = 4.0;  // cm per frame at full pace
  double swing_rad = 0.45;       // hip flexion amplitude (a "style")
  double arm_swing_rad = 0.3;
  double phase_rad = 0.0;           // gait phase at frame 0
  int ramp_frames = 40;             // start and stop ramps (0 = steady throughout)
  double turn_per_frame_rad = 0.0;  // > 0: a curving walk
  bool side_names = true;           // joint names with _L/_R
};

// The Hips local frame is the body frame turned so local +X is up (as in the Bandai files);
// child offsets are written in that local frame.
inline Eigen::Quaterniond hips_base() {
  return Eigen::Quaterniond(Eigen::AngleAxisd(kPi / 2, Eigen::Vector3d::UnitZ()));  // X -> Y
}

inline Skeleton gait_skeleton(bool side_names = true) {
  const Eigen::Quaterniond inv = hips_base().conjugate();
  auto off = [&](double x, double y, double z) {
    return Eigen::Vector3d(inv * Eigen::Vector3d(x, y, z));
  };
  const std::vector<Channel> six = {Channel::Xposition, Channel::Yposition, Channel::Zposition,
                                    Channel::Zrotation, Channel::Xrotation, Channel::Yrotation};
  const std::string l = side_names ? "_L" : "A", r = side_names ? "_R" : "B";
  Skeleton s;
  auto add = [&](const std::string& name, int parent, Eigen::Vector3d offset, bool end = false) {
    Joint j;
    j.name = name;
    j.parent = parent;
    j.offset = offset;
    j.channels = six;
    j.has_end_site = end;
    s.joints.push_back(j);
    return s.joint_count() - 1;
  };
  const int root = add("joint_Root", -1, {0, 0, 0});
  const int hips = add("Hips", root, {0, 90, 0});
  const int spine = add("Spine", hips, off(0, 15, 0));
  add("Head", spine, off(0, 40, 0), true);
  const int ual = add("UpperArm" + l, spine, off(15, 25, 0));
  add("LowerArm" + l, ual, off(0, -28, 0), true);
  const int uar = add("UpperArm" + r, spine, off(-15, 25, 0));
  add("LowerArm" + r, uar, off(0, -28, 0), true);
  for (const std::string& side : {l, r}) {
    const double x = side == l ? 10 : -10;
    const int up = add("UpperLeg" + side, hips, off(x, -5, 0));
    const int lo = add("LowerLeg" + side, up, off(0, -40, 0));
    const int ft = add("Foot" + side, lo, off(0, -40, 0));
    add("Toes" + side, ft, off(0, -5, 12), true);
  }
  return s;
}

inline double smooth_ramp(double x) {
  x = std::clamp(x, 0.0, 1.0);
  return x * x * (3 - 2 * x);
}

// Phase of the gait at frame t: the left foot is furthest ahead where sin(phase) = 1.
inline double gait_phase(const GaitParams& p, double t) {
  return 2 * kPi * t / p.period_frames + p.phase_rad;
}

inline Motion make_gait(const GaitParams& p) {
  Motion m = make_rest_motion(gait_skeleton(p.side_names), p.frames, 1.0 / 30.0);
  const Skeleton& s = m.skeleton();
  const Eigen::Vector3d lateral =
      hips_base().conjugate() * Eigen::Vector3d::UnitX();  // body X, local
  const Eigen::Vector3d body_z = hips_base().conjugate() * Eigen::Vector3d::UnitZ();
  auto about = [](double a, const Eigen::Vector3d& axis) {
    return Eigen::Quaterniond(Eigen::AngleAxisd(a, axis));
  };
  Eigen::Vector2d xz = p.start_xz;
  double heading = p.heading_rad;
  const std::string l = p.side_names ? "_L" : "A", r = p.side_names ? "_R" : "B";
  for (int f = 0; f < p.frames; ++f) {
    const double env = p.ramp_frames > 0 ? smooth_ramp(double(f) / p.ramp_frames) *
                                               smooth_ramp(double(p.frames - 1 - f) / p.ramp_frames)
                                         : 1.0;
    const double th = gait_phase(p, f);
    if (f > 0) {
      heading += p.turn_per_frame_rad;
      xz += p.speed_per_frame * env * Eigen::Vector2d(std::sin(heading), std::cos(heading));
    }
    const double yaw = heading + 0.08 * env * std::sin(th);
    m.rotation(f, s.find("Hips")) =
        (Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitY())) * hips_base())
            .normalized();
    m.translation(f, s.find("Hips")) =
        Eigen::Vector3d(xz.x(), 90 + 2 * env * std::cos(2 * th), xz.y());
    m.rotation(f, s.find("Spine")) = about(0.05 * env * std::sin(th), body_z);
    const double a = p.swing_rad * env;
    // Rotating the leg about +X swings the foot backward, so the left leg uses -sin.
    m.rotation(f, s.find("UpperLeg" + l)) = about(-a * std::sin(th), lateral);
    m.rotation(f, s.find("UpperLeg" + r)) = about(a * std::sin(th), lateral);
    m.rotation(f, s.find("LowerLeg" + l)) = about(0.8 * a * (1 + std::cos(th + 0.5)), lateral);
    m.rotation(f, s.find("LowerLeg" + r)) = about(0.8 * a * (1 - std::cos(th + 0.5)), lateral);
    m.rotation(f, s.find("Foot" + l)) = about(-0.3 * a * std::cos(th), lateral);
    m.rotation(f, s.find("Foot" + r)) = about(0.3 * a * std::cos(th), lateral);
    m.rotation(f, s.find("UpperArm" + l)) = about(p.arm_swing_rad * env * std::sin(th), lateral);
    m.rotation(f, s.find("UpperArm" + r)) = about(-p.arm_swing_rad * env * std::sin(th), lateral);
  }
  return m;
}

// A one-shot motion: standing still, raising and lowering the right arm once.
inline Motion make_arm_raise(int frames, double height_rad, Eigen::Vector2d at = {0, 0},
                             double heading_rad = 0) {
  Motion m = make_rest_motion(gait_skeleton(), frames, 1.0 / 30.0);
  const Skeleton& s = m.skeleton();
  const Eigen::Vector3d body_z = hips_base().conjugate() * Eigen::Vector3d::UnitZ();
  for (int f = 0; f < frames; ++f) {
    const double u = double(f) / (frames - 1);
    const double raise = height_rad * std::sin(kPi * u) * std::sin(kPi * u);
    m.rotation(f, s.find("Hips")) =
        (Eigen::Quaterniond(
             Eigen::AngleAxisd(heading_rad + 0.02 * std::sin(3 * u), Eigen::Vector3d::UnitY())) *
         hips_base())
            .normalized();
    m.translation(f, s.find("Hips")) = Eigen::Vector3d(at.x() + 0.3 * u, 90, at.y());
    m.rotation(f, s.find("UpperArm_R")) = Eigen::Quaterniond(Eigen::AngleAxisd(-raise, body_z));
    m.rotation(f, s.find("Spine")) = Eigen::Quaterniond(Eigen::AngleAxisd(0.05 * raise, body_z));
  }
  return m;
}

}  // namespace manimo::test
