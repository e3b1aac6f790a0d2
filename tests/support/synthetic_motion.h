// Small synthetic motions for the space-engine tests: a 5-joint chain (a static root, a
// moving body root with 6 channels, three rotating joints, an End Site on the last).
#pragma once
#include <Eigen/Geometry>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "core/motion/kinematics.h"
#include "core/motion/motion.h"

namespace manimo::test {

inline Skeleton chain_skeleton() {
  Skeleton s;
  auto add = [&](const std::string& name, int parent, Eigen::Vector3d offset, bool position) {
    Joint j;
    j.name = name;
    j.parent = parent;
    j.offset = offset;
    if (position) j.channels = {Channel::Xposition, Channel::Yposition, Channel::Zposition};
    j.channels.insert(j.channels.end(),
                      {Channel::Zrotation, Channel::Xrotation, Channel::Yrotation});
    s.joints.push_back(j);
  };
  add("joint_Root", -1, {0, 0, 0}, true);
  add("Hips", 0, {0, 90, 0}, true);
  add("Spine", 1, {0, 10, 0}, false);
  add("Shoulder", 2, {15, 30, 0}, false);
  add("Wrist", 3, {0, -40, 5}, false);
  s.joints.back().has_end_site = true;
  s.joints.back().end_site_offset = {0, -10, 0};
  return s;
}

// A walking-like clip: the body root moves forward along `heading_rad` with speed
// `speed_cm` per frame and sways; the other joints swing with amplitude `amp` (rad).
inline Motion chain_motion(int frames, double heading_rad, double speed_cm, double amp,
                           double phase) {
  Motion m = make_rest_motion(chain_skeleton(), frames, 1.0 / 30.0);
  const Eigen::Vector3d fwd(std::sin(heading_rad), 0, std::cos(heading_rad));
  for (int f = 0; f < frames; ++f) {
    const double t = 2.0 * M_PI * f / frames + phase;
    const double h = heading_rad + 0.2 * std::sin(t);
    m.rotation(f, 1) = Eigen::AngleAxisd(h, Eigen::Vector3d::UnitY()) *
                       Eigen::AngleAxisd(0.1 * std::sin(2 * t), Eigen::Vector3d::UnitX());
    m.translation(f, 1) = Eigen::Vector3d(0, 90 + 2 * std::sin(2 * t), 0) + f * speed_cm * fwd;
    m.rotation(f, 2) =
        Eigen::Quaterniond(Eigen::AngleAxisd(amp * std::sin(t), Eigen::Vector3d::UnitZ()));
    m.rotation(f, 3) = Eigen::AngleAxisd(amp * std::cos(t), Eigen::Vector3d::UnitX()) *
                       Eigen::AngleAxisd(0.5 * amp, Eigen::Vector3d::UnitY());
    m.rotation(f, 4) =
        Eigen::Quaterniond(Eigen::AngleAxisd(amp * std::sin(t + 1), Eigen::Vector3d::UnitX()));
  }
  return m;
}

// Max distance between corresponding joint positions of two motions over all frames (cm).
inline double max_joint_error_cm(const Motion& a, const Motion& b) {
  const auto pa = joint_positions_all_frames(a), pb = joint_positions_all_frames(b);
  double worst = 0.0;
  for (size_t i = 0; i < pa.size(); ++i) worst = std::max(worst, (pa[i] - pb[i]).norm());
  return worst;
}

// Unit quaternions, finite numbers, every bone (except the body root's link to its
// parent, which carries the body's translation) keeps its frame-0 length.
inline std::string motion_validity_problem(const Motion& m, int body_root) {
  for (const auto& q : m.rotations) {
    if (!std::isfinite(q.squaredNorm())) return "non-finite rotation";
    if (std::abs(q.norm() - 1.0) > 1e-9) return "non-unit rotation";
  }
  for (const auto& t : m.translations)
    if (!t.allFinite()) return "non-finite translation";
  const auto pos = joint_positions_all_frames(m);
  const int J = m.joint_count();
  for (int j = 0; j < J; ++j) {
    const int parent = m.skeleton().joints[j].parent;
    if (parent < 0 || j == body_root) continue;
    const double rest = (pos[j] - pos[parent]).norm();
    for (int f = 1; f < m.frame_count; ++f) {
      const double len =
          (pos[static_cast<size_t>(f) * J + j] - pos[static_cast<size_t>(f) * J + parent]).norm();
      if (std::abs(len - rest) > 1e-6 * std::max(1.0, rest))
        return "bone length of " + m.skeleton().joints[j].name + " changes";
    }
  }
  return "";
}

}  // namespace manimo::test
