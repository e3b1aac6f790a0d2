// Grab motions of the demo library: from the rest pose (arms down) the right hand reaches a
// target in front of the body (the paper's Fig. 2 uses a 3x3 grid of targets). The arm is
// solved with two-bone IK; the hips, spine and chest lean toward far or low targets; the
// root stays in place and the feet stay planted.
#pragma once
#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/motion/motion.h"

namespace manimo {

// One target of the grid. row 0 = high, 2 = low; column 0 = the character's right (outside),
// 2 = across the body to its left.
struct GrabTarget {
  std::string name;  // e.g. "grab_high_right"
  int row = 0, column = 0;
  std::string row_name, column_name;
  Eigen::Vector3d target_cm = Eigen::Vector3d::Zero();  // world, the root stands at x = z = 0
};

// The 3x3 grid: heights 150/120/90 cm, columns x = -50/-20/+10 cm, 40 cm in front.
std::vector<GrabTarget> demo_grab_targets();

// Timing of every grab clip: 90 frames at 60 fps; the reach takes the first 72 frames
// (quintic ease-in/out), then the hand holds at the target.
struct GrabTiming {
  static constexpr int frames = 90;
  static constexpr double frame_time_s = 1.0 / 60.0;
  static constexpr int reach_frames = 72;
};

// The body lean chosen for a target (degrees): the least lean that brings the target well
// inside the arm's reach, and a twist that turns the right shoulder toward it.
struct GrabLean {
  double lean_deg = 0;
  double twist_deg = 0;
};
GrabLean grab_lean_for(const Eigen::Vector3d& target_cm);

Motion make_grab_motion(const Eigen::Vector3d& target_cm);

}  // namespace manimo
