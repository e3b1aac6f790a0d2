// The body root's world transform and heading. Y is up. Heading h is the yaw of the body's
// forward direction: forward (sin h, 0, cos h), so h = 0 faces +Z and h = +90 degrees faces +X.
#pragma once
#include <Eigen/Geometry>
#include <vector>

#include "core/motion/motion.h"

namespace manimo {

// The world rotation and translation of the body root's (static) parent chain, from frame 0.
struct RigidTransform {
  Eigen::Quaterniond rotation = Eigen::Quaterniond::Identity();
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();
};
RigidTransform parent_world_transform(const Motion& motion, int body_root);

// World orientation and position of the body root in one frame.
RigidTransform body_root_world(const Motion& motion, int body_root, const RigidTransform& parent,
                               int frame);

// Heading (radians) of a world orientation: the yaw of orientation * forward_local.
double heading_of(const Eigen::Quaterniond& world_orientation,
                  const Eigen::Vector3d& forward_local);

// Per-frame heading of the body root, unwrapped so consecutive frames never jump by 2 pi.
std::vector<double> body_headings_rad(const Motion& motion, int body_root,
                                      const Eigen::Vector3d& forward_local);

// Circular mean of headings[begin, end).
double mean_heading_rad(const std::vector<double>& headings, int begin, int end);

Eigen::Quaterniond yaw_rotation(double heading_rad);

}  // namespace manimo
