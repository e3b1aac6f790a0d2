// Walk cycles of the demo library in the paper's three styles (Fig. 8): normal, big arm
// swing and catwalk (feet crossing the midline, more hip sway). The feet are driven
// procedurally (a stance foot stays planted in world space, a swing foot follows an arc)
// and the legs are solved with two-bone IK, so the feet do not slide. The root moves along
// +Z at a constant speed; the clip starts in steady gait.
#pragma once
#include <string>
#include <vector>

#include "core/motion/motion.h"

namespace manimo {

enum class WalkStyle { normal, big_arm_swing, catwalk };
const char* walk_style_name(WalkStyle s);  // "normal", "big_arm_swing", "catwalk"

// stride_cm: distance covered in one gait cycle (two steps); amplitude scales the style's
// arm swing, hip sway and pelvis rotation.
struct WalkParams {
  std::string name;  // e.g. "walk_catwalk_2"
  WalkStyle style = WalkStyle::normal;
  double stride_cm = 110;
  double speed_cm_s = 110;
  double amplitude = 1;
  int cycles = 4;

  double cycle_s() const { return stride_cm / speed_cm_s; }
};

// The style's gait shape at amplitude 1 (scaled by WalkParams::amplitude where noted).
struct WalkStyleShape {
  double foot_x_cm;        // |x| of the foot plants; negative = the feet cross the midline
  double arm_swing_deg;    // shoulder swing, forward and back (scaled)
  double elbow_flex_deg;   // elbow bend at the back of the swing
  double elbow_extra_deg;  // extra bend at the front of the swing (scaled)
  double hip_sway_cm;      // lateral root shift over the stance foot (scaled)
  double pelvis_roll_deg;  // hip drop on the swing side (scaled)
  double pelvis_yaw_deg;   // pelvis turn with the leading leg (scaled)
  double chest_counter;    // chest yaw against the pelvis, as a multiple of the pelvis yaw
  double foot_lift_cm;     // swing ankle lift
};
WalkStyleShape walk_style_shape(WalkStyle s);

// Fraction of the gait cycle each foot is on the ground (so 2 * (duty - 0.5) is double support).
constexpr double kWalkStanceFraction = 0.6;
constexpr double kWalkFrameTime_s = 1.0 / 60.0;

// The 12 demo walks: each style with 4 variations of stride, speed and amplitude.
std::vector<WalkParams> demo_walk_set();

Motion make_walk_motion(const WalkParams& p);

// True when `side_is_left` foot is in stance at time t of a walk with these parameters (the
// ground truth for the no-sliding test).
bool walk_foot_in_stance(const WalkParams& p, bool side_is_left, double t_s);

}  // namespace manimo
