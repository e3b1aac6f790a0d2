#include "core/demo/demo_walk.h"

#include <cmath>

#include "core/demo/demo_rig.h"
#include "core/demo/demo_skeleton.h"

namespace manimo {

namespace dj = demo_joint;
using Eigen::AngleAxisd;
using Eigen::Quaterniond;
using Eigen::Vector3d;

namespace {
constexpr double kTwoPi = 2 * M_PI;

// A foot's phase offset in the gait cycle: the left foot strikes at phase 0, the right at 0.5.
double foot_offset(bool left) { return left ? 0.0 : 0.5; }

// Where the foot is at time t: the ankle's world position and the foot's world orientation.
struct FootState {
  Vector3d ankle_cm;
  Quaterniond orientation;
  bool stance;
};

FootState foot_state(const WalkParams& p, const WalkStyleShape& shape, bool left, double t_s) {
  const DemoBody b;
  const double psi = t_s / p.cycle_s() - foot_offset(left);
  const double n = std::floor(psi);
  const double w = psi - n;
  // Plant n is under the root at mid-stance of cycle n (the root moves at constant speed).
  auto plant_z = [&](double k) {
    return p.stride_cm * (k + foot_offset(left) + kWalkStanceFraction / 2);
  };
  const double x = left ? shape.foot_x_cm : -shape.foot_x_cm;
  // Toes turn out slightly in the normal styles; the catwalk places them straight.
  const double toe_out_deg = shape.foot_x_cm > 0 ? (left ? 6.0 : -6.0) : 0.0;
  const Quaterniond heading = rot_y(toe_out_deg);
  FootState s;
  if (w < kWalkStanceFraction) {
    s.ankle_cm = Vector3d(x, b.ankle_height_cm, plant_z(n));
    s.orientation = heading;
    s.stance = true;
    return s;
  }
  const double u = (w - kWalkStanceFraction) / (1 - kWalkStanceFraction);
  const double z = plant_z(n) + (plant_z(n + 1) - plant_z(n)) * ease_in_out(u);
  const double y = b.ankle_height_cm + shape.foot_lift_cm * std::sin(M_PI * u);
  // Toe down after push-off, toe up before heel strike (positive X rotation = toe down).
  const double pitch_deg = 12 * std::sin(kTwoPi * u);
  s.ankle_cm = Vector3d(x, y, z);
  s.orientation = heading * rot_x(pitch_deg);
  s.stance = false;
  return s;
}

// The root's horizontal position and rotation at time t (the height comes later).
struct RootState {
  Vector3d position_cm;
  Quaterniond rotation;
  double yaw_deg, roll_deg;
};

RootState root_state(const WalkParams& p, const WalkStyleShape& shape, double t_s) {
  const double phi = t_s / p.cycle_s();
  // Sway and roll peak at mid-stance of the left foot (phase 0.3) and of the right (0.8).
  const double side = std::sin(kTwoPi * (phi - 0.05));
  RootState r;
  r.yaw_deg = -p.amplitude * shape.pelvis_yaw_deg * std::cos(kTwoPi * phi);
  r.roll_deg = p.amplitude * shape.pelvis_roll_deg * side;
  r.position_cm = Vector3d(p.amplitude * shape.hip_sway_cm * side, 0, p.speed_cm_s * t_s);
  r.rotation = rot_y(r.yaw_deg) * rot_x(3) * rot_z(r.roll_deg);
  return r;
}

// Frames of margin computed on either side of the clip so that the smoothed root height is
// steady at the clip's ends too (the gait has no start or stop).
constexpr int kMarginFrames = 30;
constexpr int kHeightSmoothingRadius = 2;
}  // namespace

const char* walk_style_name(WalkStyle s) {
  switch (s) {
    case WalkStyle::normal:
      return "normal";
    case WalkStyle::big_arm_swing:
      return "big_arm_swing";
    case WalkStyle::catwalk:
      return "catwalk";
  }
  return "?";
}

WalkStyleShape walk_style_shape(WalkStyle s) {
  switch (s) {
    case WalkStyle::big_arm_swing:
      return {9, 48, 20, 35, 2.0, 3, 6, 2.2, 9};
    case WalkStyle::catwalk:
      return {-2.5, 14, 10, 8, 4.5, 8, 9, 1.3, 8};
    case WalkStyle::normal:
    default:
      return {9, 20, 12, 12, 2.0, 3, 5, 1.5, 9};
  }
}

std::vector<WalkParams> demo_walk_set() {
  struct Variation {
    double stride_cm, speed_cm_s, amplitude;
  };
  // Variations of stride, speed and amplitude (the same four for every style). Each gait
  // cycle lasts a whole number of frames (60, 69, 54, 63), so a clip's cycles repeat exactly
  // and one cycle can be cut without a seam.
  const Variation variations[4] = {
      {110, 110, 1.0}, {92, 80, 0.7}, {126, 140, 1.2}, {105, 100, 1.4}};
  std::vector<WalkParams> out;
  for (WalkStyle style : {WalkStyle::normal, WalkStyle::big_arm_swing, WalkStyle::catwalk})
    for (int v = 0; v < 4; ++v) {
      WalkParams p;
      p.style = style;
      p.name = std::string("walk_") + walk_style_name(style) + "_" + std::to_string(v + 1);
      p.stride_cm = variations[v].stride_cm;
      p.speed_cm_s = variations[v].speed_cm_s;
      p.amplitude = variations[v].amplitude;
      out.push_back(p);
    }
  return out;
}

bool walk_foot_in_stance(const WalkParams& p, bool side_is_left, double t_s) {
  return foot_state(p, walk_style_shape(p.style), side_is_left, t_s).stance;
}

Motion make_walk_motion(const WalkParams& p) {
  const WalkStyleShape shape = walk_style_shape(p.style);
  const int frames = static_cast<int>(std::lround(p.cycles * p.cycle_s() / kWalkFrameTime_s));
  Motion m = make_rest_motion(demo_skeleton(), frames, kWalkFrameTime_s);

  // Root height: as high as standing allows, but low enough that the stance legs reach
  // their ankles in every frame (the pelvis dips in double support), smoothed under that cap.
  const double standing_cm = DemoBody::hips_height_cm - 1;
  std::vector<double> cap;
  for (int f = -kMarginFrames; f < frames + kMarginFrames; ++f) {
    const double t = f * kWalkFrameTime_s;
    const RootState r = root_state(p, shape, t);
    double c = standing_cm;
    // Only stance feet bind: a swing foot out of reach is pulled toward the hip by the IK,
    // i.e. lifted, which cannot touch the ground.
    for (bool left : {true, false}) {
      const FootState foot = foot_state(p, shape, left, t);
      if (!foot.stance) continue;
      c = std::min(c, max_root_height_for_ankle(r.position_cm, r.rotation,
                                                left ? Side::left : Side::right, foot.ankle_cm));
    }
    cap.push_back(c);
  }
  const std::vector<double> height = smooth_under_cap(cap, kHeightSmoothingRadius);

  for (int f = 0; f < frames; ++f) {
    const double t = f * kWalkFrameTime_s;
    const double phi = t / p.cycle_s();
    const RootState r = root_state(p, shape, t);
    Vector3d root = r.position_cm;
    root.y() = height[f + kMarginFrames];
    set_root_pose(m, f, root, r.rotation);

    // Torso: the spine undoes most of the pelvis roll, the chest turns against the pelvis,
    // and the neck keeps the head looking ahead.
    const double chest_yaw = -shape.chest_counter * r.yaw_deg;
    m.rotation(f, dj::spine) = rot_y(0.4 * chest_yaw) * rot_z(-0.7 * r.roll_deg) * rot_x(-2);
    m.rotation(f, dj::chest) = rot_y(0.6 * chest_yaw) * rot_z(-0.2 * r.roll_deg);
    const double head_yaw = -(r.yaw_deg + chest_yaw);
    m.rotation(f, dj::neck) = rot_y(0.5 * head_yaw) * rot_x(-1);
    m.rotation(f, dj::head) = rot_y(0.5 * head_yaw) * rot_z(-0.1 * r.roll_deg);

    // Legs: knees bend toward the pelvis' forward direction.
    const Vector3d knee_pole = r.rotation * Vector3d::UnitZ();
    for (bool left : {true, false}) {
      const FootState foot = foot_state(p, shape, left, t);
      pose_leg(m, f, left ? Side::left : Side::right, foot.ankle_cm, foot.orientation, knee_pole);
    }

    // Arms swing against the legs: at the left heel strike (phase 0) the right arm is forward.
    // Positive X rotation swings an arm back; negative X bends an elbow forward.
    const double swing = p.amplitude * shape.arm_swing_deg;
    for (bool left : {true, false}) {
      const double angle = (left ? 1 : -1) * swing * std::cos(kTwoPi * phi);
      const double forward = std::max(0.0, -angle) / std::max(1.0, swing);
      const double elbow = shape.elbow_flex_deg + p.amplitude * shape.elbow_extra_deg * forward;
      const double abduction = left ? 6 : -6;
      m.rotation(f, left ? dj::left_upper_arm : dj::right_upper_arm) =
          rot_z(abduction) * rot_x(angle);
      m.rotation(f, left ? dj::left_forearm : dj::right_forearm) = rot_x(-elbow);
      m.rotation(f, left ? dj::left_hand : dj::right_hand) = rot_x(-0.3 * elbow);
    }
  }
  return m;
}

}  // namespace manimo
