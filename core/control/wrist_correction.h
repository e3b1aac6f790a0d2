// The exact finish for a wrist target (`manimo solve --exact`): after the solver, the
// synthesised wrist is usually within a centimetre or two of the target; this moves it
// onto the target with two-bone IK on the arm (shoulder, elbow, wrist), faded in over the
// approach and out after the peak so the motion stays smooth.
//
// The correction is a world offset `delta` (target minus achieved). Frame f's wrist goal is
// its own wrist + a(f) * delta, with a = 1 on the plateau (every frame from the first to the
// last whose wrist is within |delta.y| + 1 cm of the peak height, so no other frame can
// overtake the corrected peak), a smoothstep from 0 at frame 0 up to the plateau, and down
// to 0 at the last frame after it. For wrist_end the plateau is the last frame. The upper
// arm and elbow are rotated (their local rotations only; the hand keeps its own), so the
// skeleton's bone lengths never change.
#pragma once
#include <Eigen/Core>

#include "core/base/result.h"
#include "core/control/quantities.h"
#include "core/motion/motion.h"

namespace manimo {

struct WristCorrection {
  double error_before_cm = 0;              // |achieved - target| of the chosen quantity, before
  double error_after_cm = 0;               // and after the correction
  double max_joint_change_deg = 0;         // the largest change to any joint's local rotation
  int plateau_begin = 0, plateau_end = 0;  // frames [begin, end] at full correction
  bool reached = true;  // false when some frame's goal was beyond the arm's reach
};

// `which` is QuantityId::wrist_peak or wrist_end; `target` in the body frame at the
// motion's start (as measure_quantities reports it). Errors: another quantity, a skeleton
// without a wrist two joints below a shoulder, a motion of fewer than 2 frames.
Result<WristCorrection> correct_wrist(Motion& motion, const QuantityJoints& joints,
                                      QuantityId which, const Eigen::Vector3d& target,
                                      const QuantityOptions& options = {});

}  // namespace manimo
