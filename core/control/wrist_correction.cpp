#include "core/control/wrist_correction.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/motion/kinematics.h"
#include "core/motion/two_bone_ik.h"

namespace manimo {

namespace {

double smoothstep(double t) {
  t = std::clamp(t, 0.0, 1.0);
  return t * t * (3 - 2 * t);
}

double angle_deg(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  return a.angularDistance(b) * 180.0 / 3.14159265358979323846;
}

}  // namespace

Result<WristCorrection> correct_wrist(Motion& motion, const QuantityJoints& joints,
                                      QuantityId which, const Eigen::Vector3d& target,
                                      const QuantityOptions& options) {
  if (which != QuantityId::wrist_peak && which != QuantityId::wrist_end)
    return Error{std::string("--exact corrects wrist_peak and wrist_end targets, not ") +
                 quantity_info(which).name};
  const int n = motion.frame_count;
  const int wrist = joints.wrist;
  if (n < 2) return Error{"--exact: the motion has fewer than 2 frames"};
  if (wrist < 0 || wrist >= motion.joint_count())
    return Error{"--exact: the skeleton has no right wrist joint"};
  const int elbow = motion.skeleton().joints[wrist].parent;
  const int shoulder = elbow >= 0 ? motion.skeleton().joints[elbow].parent : -1;
  if (shoulder < 0) return Error{"--exact: the wrist has no elbow and shoulder above it"};
  const int above = motion.skeleton().joints[shoulder].parent;

  QuantityOptions measure = options;
  measure.mask.fill(false);
  measure.mask[static_cast<int>(which)] = true;
  const auto measured = [&](const MotionQuantities& q) {
    return which == QuantityId::wrist_peak ? q.wrist_peak : q.wrist_end;
  };
  const MotionQuantities before = measure_quantities(motion, joints, measure);
  WristCorrection report;
  report.error_before_cm = (measured(before) - target).norm();
  if (!std::isfinite(report.error_before_cm)) return Error{"--exact: the wrist is not measurable"};

  const BodyStartFrame start = body_start_frame(motion, joints);
  std::vector<WorldPose> poses(n);
  for (int f = 0; f < n; ++f) forward_kinematics(motion, f, poses[f]);
  const int key = which == QuantityId::wrist_peak ? before.wrist_peak_frame : n - 1;
  const Eigen::Vector3d delta = start.to_world(target) - poses[key].positions[wrist];

  // The plateau: every frame between the first and last whose wrist is near the peak height.
  int begin = key, end = key;
  if (which == QuantityId::wrist_peak) {
    const double floor_y = poses[key].positions[wrist].y() - std::abs(delta.y()) - 1.0;
    for (int f = 0; f < n; ++f)
      if (poses[f].positions[wrist].y() >= floor_y)
        begin = std::min(begin, f), end = std::max(end, f);
  }
  report.plateau_begin = begin, report.plateau_end = end;
  const auto weight = [&](int f) {
    if (f >= begin && f <= end) return 1.0;
    if (f < begin) return smoothstep(static_cast<double>(f) / begin);
    return smoothstep(static_cast<double>(n - 1 - f) / (n - 1 - end));
  };

  for (int f = 0; f < n; ++f) {
    const double a = weight(f);
    if (a <= 0) continue;
    const WorldPose& p = poses[f];
    const Eigen::Quaterniond parent_world =
        above >= 0 ? p.orientations[above] : Eigen::Quaterniond::Identity();
    Eigen::Quaterniond& ls = motion.rotation(f, shoulder);
    Eigen::Quaterniond& le = motion.rotation(f, elbow);
    const Eigen::Quaterniond old_ls = ls, old_le = le;
    const bool reached = reach_keeping_bend(
        p.positions[shoulder], p.positions[elbow], p.positions[wrist], parent_world,
        p.orientations[shoulder], p.positions[wrist] + a * delta, ls, le);
    report.reached = report.reached && reached;
    report.max_joint_change_deg =
        std::max({report.max_joint_change_deg, angle_deg(old_ls, ls), angle_deg(old_le, le)});
  }
  report.error_after_cm = (measured(measure_quantities(motion, joints, measure)) - target).norm();
  return report;
}

}  // namespace manimo
