// The body's root and facing, and moving a clip into the common frame: its body root starts
// at the horizontal origin, facing +Z. Y is up. Heading h is the yaw of the body's forward
// direction: forward (sin h, 0, cos h), so h = 0 faces +Z and h = +90 degrees faces +X.
#pragma once
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "core/motion/body_frame.h"
#include "core/motion/motion.h"

namespace manimo {

// What preprocessing learns about a skeleton from the clips of a set. Valid when body_root
// is a joint index and forward_local is a unit vector.
struct BodyLayout {
  // The topmost joint whose rotation or translation varies (within or across clips). Joints
  // above it are static (Bandai: joint_Root above Hips).
  int body_root = 0;
  // The body root's forward axis in its local frame, and its up axis (for the heading).
  Eigen::Vector3d forward_local = Eigen::Vector3d::UnitZ();
  Eigen::Vector3d up_local = Eigen::Vector3d::UnitY();
  // The lowest leaf joint of each leg (Bandai: Toes_L / Toes_R), -1 when not identified.
  int left_foot = -1;
  int right_foot = -1;
  std::string
      forward_source;  // how forward_local was found: "hips", "hips+travel", "travel", "default"
};

int find_body_root(const std::vector<const Motion*>& motions);

// Body root, feet and forward axis. Feet are the two lowest leaves below the body root; left
// and right come from the names ("_L", "Left", ...). Forward = left-hip-to-right-hip axis x
// up when the sides are known, else the mean horizontal travel direction, else +Z local.
// When the clips travel and their mean travel direction is within 30 degrees of the hips'
// forward, forward is that travel direction (so a walk set's mean path runs along +Z).
BodyLayout analyse_body(const std::vector<const Motion*>& motions);

// Applies the world-space motion "translate by -start_xz, then turn by -heading_rad about the
// origin" to the body root of every frame (so that a body facing `heading_rad` at start_xz
// ends up at the origin facing +Z). Joints below the body root follow; joints above it stay.
void move_to_common_frame(Motion& motion, int body_root, double heading_rad,
                          const Eigen::Vector2d& start_xz);

// The facing used for the common frame: the circular mean heading over the whole clip when
// `whole_clip` (one gait cycle: the pelvis swing averages out), else over its first 0.5 s.
double clip_facing_rad(const Motion& motion, const BodyLayout& body, bool whole_clip);

// Moves `motion` so its body root starts at the origin with clip_facing_rad() = 0.
void to_common_frame(Motion& motion, const BodyLayout& body, bool whole_clip);

}  // namespace manimo
