#include "core/motion/body_frame.h"

#include <cmath>

namespace manimo {

namespace {
constexpr double kPi = 3.14159265358979323846;
}

RigidTransform parent_world_transform(const Motion& motion, int body_root) {
  RigidTransform t;
  std::vector<int> chain;  // body_root's ancestors, root first
  for (int j = motion.skeleton().joints[body_root].parent; j >= 0;
       j = motion.skeleton().joints[j].parent)
    chain.insert(chain.begin(), j);
  for (auto it = chain.begin(); it != chain.end(); ++it) {
    t.translation += t.rotation * motion.translation(0, *it);
    t.rotation = (t.rotation * motion.rotation(0, *it)).normalized();
  }
  return t;
}

RigidTransform body_root_world(const Motion& motion, int body_root, const RigidTransform& parent,
                               int frame) {
  RigidTransform w;
  w.rotation = (parent.rotation * motion.rotation(frame, body_root)).normalized();
  w.translation = parent.translation + parent.rotation * motion.translation(frame, body_root);
  return w;
}

double heading_of(const Eigen::Quaterniond& world_orientation,
                  const Eigen::Vector3d& forward_local) {
  const Eigen::Vector3d f = world_orientation * forward_local;
  return std::atan2(f.x(), f.z());
}

std::vector<double> body_headings_rad(const Motion& motion, int body_root,
                                      const Eigen::Vector3d& forward_local) {
  const RigidTransform parent = parent_world_transform(motion, body_root);
  std::vector<double> h(motion.frame_count);
  for (int f = 0; f < motion.frame_count; ++f) {
    h[f] = heading_of(body_root_world(motion, body_root, parent, f).rotation, forward_local);
    if (f > 0) h[f] += 2 * kPi * std::round((h[f - 1] - h[f]) / (2 * kPi));
  }
  return h;
}

double mean_heading_rad(const std::vector<double>& headings, int begin, int end) {
  double s = 0, c = 0;
  for (int f = begin; f < end; ++f) {
    s += std::sin(headings[f]);
    c += std::cos(headings[f]);
  }
  return std::atan2(s, c);
}

Eigen::Quaterniond yaw_rotation(double heading_rad) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(heading_rad, Eigen::Vector3d::UnitY()));
}

}  // namespace manimo
