// The demo library's skeleton: the paper's 17 joints (Fig. 1). Centimetres, Y up, the
// character faces +Z (its left is +X). In the rest pose (all rotations identity) it stands
// upright with the arms hanging down; the spine bones point up (+Y) and every limb bone down
// its segment's local -Y (what two_bone_ik.h's segment frames assume).
#pragma once
#include "core/motion/skeleton.h"

namespace manimo {

// Indices of the demo skeleton's joints (file order).
namespace demo_joint {
enum : int {
  hips,
  spine,
  chest,
  neck,
  head,
  left_upper_arm,
  left_forearm,
  left_hand,
  right_upper_arm,
  right_forearm,
  right_hand,
  left_thigh,
  left_shin,
  left_foot,
  right_thigh,
  right_shin,
  right_foot,
  count
};
}  // namespace demo_joint

// Body measurements of the demo character (cm).
struct DemoBody {
  static constexpr double hips_height_cm = 95;  // root above the ground in the rest pose
  static constexpr double upper_arm_cm = 30;
  static constexpr double forearm_cm = 26;
  static constexpr double thigh_cm = 43;
  static constexpr double shin_cm = 41;
  static constexpr double ankle_height_cm = 6;  // ankle joint above the sole
};

// Hips: Xposition Yposition Zposition Zrotation Xrotation Yrotation; the other 16 joints
// Zrotation Xrotation Yrotation. End Sites: head top, hand tips and toes.
Skeleton demo_skeleton();

// Which side of the body a limb is on.
enum class Side { left, right };

}  // namespace manimo
