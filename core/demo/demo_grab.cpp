#include "core/demo/demo_grab.h"

#include <algorithm>
#include <cmath>

#include "core/demo/demo_rig.h"
#include "core/demo/demo_skeleton.h"
#include "core/motion/kinematics.h"

namespace manimo {

namespace dj = demo_joint;
using Eigen::AngleAxisd;
using Eigen::Quaterniond;
using Eigen::Vector3d;

namespace {
// Fractions of the lean taken by the hips, spine and chest (the rest of the bend is in the
// legs' IK, which keeps the feet planted).
constexpr double kHipsShare = 0.3, kSpineShare = 0.35, kChestShare = 0.35;
// The target must end this far inside the arm's full length, so the elbow stays bent.
constexpr double kReachFraction = 0.93;
constexpr double kKneeSoftening_cm = 2.0;

// The horizontal axis about which the body leans toward the target.
Vector3d lean_axis(const Vector3d& target_cm) {
  Vector3d h(target_cm.x(), 0, target_cm.z());
  if (h.norm() < 1e-9) h = Vector3d::UnitZ();
  h.normalize();
  return Vector3d::UnitY().cross(h).normalized();
}

// Sets the torso (hips rotation, spine, chest, neck) and the planted legs for a lean.
void pose_torso(Motion& m, int f, const Vector3d& axis, double lean_deg, double twist_deg) {
  const double lean = lean_deg * kDeg, twist = twist_deg * kDeg;
  // The knees are slightly soft so that the legs can follow the hips' lean without lifting
  // the feet.
  const Vector3d root = m.skeleton().joints[dj::hips].offset - Vector3d(0, kKneeSoftening_cm, 0);
  set_root_pose(m, f, root, Quaterniond(AngleAxisd(kHipsShare * lean, axis)));
  m.rotation(f, dj::spine) =
      AngleAxisd(kSpineShare * lean, axis) * AngleAxisd(0.5 * twist, Vector3d::UnitY());
  m.rotation(f, dj::chest) =
      AngleAxisd(kChestShare * lean, axis) * AngleAxisd(0.5 * twist, Vector3d::UnitY());
  // The head keeps looking ahead a little more than the torso leans.
  m.rotation(f, dj::neck) =
      Quaterniond(AngleAxisd(-0.25 * lean, axis) * AngleAxisd(-0.3 * twist, Vector3d::UnitY()));
  const DemoBody b;
  for (Side s : {Side::left, Side::right}) {
    const double x = s == Side::left ? 9 : -9;
    pose_leg(m, f, s, Vector3d(x, b.ankle_height_cm, 0), Quaterniond::Identity(),
             Vector3d::UnitZ());
  }
}

double twist_for(const Vector3d& shoulder, const Vector3d& target) {
  return 0.5 * std::atan2(target.x() - shoulder.x(), std::max(1.0, target.z() - shoulder.z())) /
         kDeg;
}
}  // namespace

std::vector<GrabTarget> demo_grab_targets() {
  const double heights[3] = {150, 120, 90};
  const char* rows[3] = {"high", "middle", "low"};
  const double xs[3] = {-50, -20, 10};
  const char* columns[3] = {"right", "center", "left"};
  std::vector<GrabTarget> out;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) {
      GrabTarget t;
      t.row = r;
      t.column = c;
      t.row_name = rows[r];
      t.column_name = columns[c];
      t.name = std::string("grab_") + rows[r] + "_" + columns[c];
      t.target_cm = Vector3d(xs[c], heights[r], 40);
      out.push_back(t);
    }
  return out;
}

GrabLean grab_lean_for(const Vector3d& target_cm) {
  const DemoBody b;
  const double reach = kReachFraction * (b.upper_arm_cm + b.forearm_cm);
  const Vector3d axis = lean_axis(target_cm);
  Motion probe = make_rest_motion(demo_skeleton(), 1, GrabTiming::frame_time_s);
  GrabLean lean;
  lean.twist_deg = twist_for(shoulder_position(probe, 0, Side::right), target_cm);
  // Low targets always get some bend; then lean further, in half-degree steps, until the
  // target is inside the reach (deterministic, no solver tolerance to depend on).
  const double low = std::clamp((130.0 - target_cm.y()) / 40.0, 0.0, 1.0);
  for (double deg = 3 + 12 * low; deg <= 80; deg += 0.5) {
    lean.lean_deg = deg;
    pose_torso(probe, 0, axis, deg, lean.twist_deg);
    if ((shoulder_position(probe, 0, Side::right) - target_cm).norm() <= reach) break;
  }
  return lean;
}

Motion make_grab_motion(const Vector3d& target_cm) {
  Motion m = make_rest_motion(demo_skeleton(), GrabTiming::frames, GrabTiming::frame_time_s);
  const GrabLean lean = grab_lean_for(target_cm);
  const Vector3d axis = lean_axis(target_cm);
  pose_torso(m, 0, axis, 0, 0);
  const Vector3d wrist_rest = forward_kinematics(m, 0).positions[dj::right_hand];
  // The elbow starts pointing straight back (the untwisted rest frame) and ends pointing
  // down and out, as people reach.
  const Vector3d pole_rest(0, 0, -1), pole_reach = Vector3d(-0.5, -1.0, 0.0).normalized();
  for (int f = 0; f < m.frame_count; ++f) {
    const double s = ease_in_out_quintic(static_cast<double>(f) / GrabTiming::reach_frames);
    pose_torso(m, f, axis, s * lean.lean_deg, s * lean.twist_deg);
    // The hand travels on a slight forward arc so it clears the thigh and belly.
    const Vector3d wrist =
        wrist_rest + s * (target_cm - wrist_rest) + std::sin(M_PI * s) * Vector3d(0, 0, 10);
    // The elbow turns down early, while the arm is still nearly straight (so it never
    // swings backward as the hand rises).
    const double w = ease_in_out(s / 0.3);
    const Vector3d pole = ((1 - w) * pole_rest + w * pole_reach).normalized();
    pose_arm(m, f, Side::right, wrist, pole);
    // The idle left arm hangs: it undoes most of the chest's lean.
    const Quaterniond chest = forward_kinematics(m, f).orientations[dj::chest];
    m.rotation(f, dj::left_upper_arm) = chest.conjugate().slerp(0.3, Quaterniond::Identity()) *
                                        AngleAxisd(4 * kDeg, Vector3d::UnitZ());
    m.rotation(f, dj::left_forearm) = AngleAxisd(-8 * kDeg * s, Vector3d::UnitX());
  }
  return m;
}

}  // namespace manimo
