// Step-over motions of the demo library (the paper's Fig. 7): from standing, the character
// steps over an obstacle in front of it, the left foot first, then the right, and stands
// again beyond it. The two parameters are each foot's clearance over the obstacle (low,
// medium, high), giving a 3x3 grid. Feet are driven procedurally and solved with IK.
#pragma once
#include <string>
#include <vector>

#include "core/motion/motion.h"

namespace manimo {

// The obstacle all step-overs clear: a bar across the path, ground to height_cm, from
// near_z_cm to far_z_cm (the character starts at z = 0 facing +Z).
struct StepOverObstacle {
  static constexpr double height_cm = 20;
  static constexpr double near_z_cm = 25;
  static constexpr double far_z_cm = 35;
};

// clearance: how far the sole's lowest point passes above the obstacle's top, per foot.
struct StepOverParams {
  std::string name;                     // e.g. "step_over_left_low_right_high"
  std::string left_level, right_level;  // "low" / "medium" / "high"
  double left_clearance_cm = 10;
  double right_clearance_cm = 10;
};

// Timing: 120 frames at 60 fps (2 s).
struct StepOverTiming {
  static constexpr int frames = 120;
  static constexpr double frame_time_s = 1.0 / 60.0;
};

// Clearances 5 / 15 / 30 cm for low / medium / high; row = left foot, column = right foot.
std::vector<StepOverParams> demo_step_over_set();

Motion make_step_over_motion(const StepOverParams& p);

// The height (cm above the ground) the generator lifts a foot's flat sole to at the top of
// its swing: obstacle height + clearance.
double step_over_planned_peak_cm(double clearance_cm);

}  // namespace manimo
