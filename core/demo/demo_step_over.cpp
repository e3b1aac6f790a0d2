#include "core/demo/demo_step_over.h"

#include <cmath>

#include "core/demo/demo_rig.h"
#include "core/demo/demo_skeleton.h"

namespace manimo {

namespace dj = demo_joint;
using Eigen::AngleAxisd;
using Eigen::Quaterniond;
using Eigen::Vector3d;

namespace {

constexpr double kFootX_cm = 9;
constexpr double kLandZ_cm = 60;  // both feet end here, beyond the obstacle
// Swing windows (s): the left foot, then the right foot.
constexpr double kLeftSwing[2] = {0.25, 0.85};
constexpr double kRightSwing[2] = {0.95, 1.7};

double window(double t, const double w[2]) { return (t - w[0]) / (w[1] - w[0]); }

// A smooth bump on [0, 1]: rises over the first 40%, falls over the last 40%, 1 in between.
double lift_profile(double u) {
  if (u <= 0 || u >= 1) return 0;
  return ease_in_out(u / 0.4) * ease_in_out((1 - u) / 0.4);
}

// The swing foot's horizontal progress: it moves forward only once lifted (and is down
// again only after passing), so the whole foot is at full height while over the obstacle.
double forward_profile(double u) { return ease_in_out((u - 0.2) / 0.6); }

struct FootPlan {
  Vector3d ankle_cm;
  Quaterniond orientation;
  double swing;  // 0 on the ground, up to 1 at full lift
};

FootPlan plan_foot(bool left, double clearance_cm, double t) {
  const DemoBody b;
  const double u = window(t, left ? kLeftSwing : kRightSwing);
  const double lift = lift_profile(u);
  const double peak_sole = step_over_planned_peak_cm(clearance_cm);
  FootPlan f;
  f.ankle_cm = Vector3d(left ? kFootX_cm : -kFootX_cm, b.ankle_height_cm + lift * peak_sole,
                        kLandZ_cm * forward_profile(u));
  // The foot stays flat (its sole horizontal) so its lowest point is the whole sole.
  f.orientation = Quaterniond::Identity();
  f.swing = lift;
  return f;
}

// Root path: two forward pushes with a pause between the steps; the weight goes over the
// right foot while the left swings, then over the left.
Vector3d root_xz(double t) {
  const double z = 0.5 * kLandZ_cm * (ease_in_out((t - 0.2) / 0.8) + ease_in_out((t - 0.9) / 0.95));
  double x = -5 * ease_in_out(t / 0.25);
  x += 10 * ease_in_out((t - 0.8) / 0.22);
  x -= 5 * ease_in_out((t - 1.7) / 0.25);
  return Vector3d(x, 0, z);
}
}  // namespace

double step_over_planned_peak_cm(double clearance_cm) {
  return StepOverObstacle::height_cm + clearance_cm;
}

std::vector<StepOverParams> demo_step_over_set() {
  const char* levels[3] = {"low", "medium", "high"};
  const double clearances[3] = {5, 15, 30};
  std::vector<StepOverParams> out;
  for (int l = 0; l < 3; ++l)
    for (int r = 0; r < 3; ++r) {
      StepOverParams p;
      p.left_level = levels[l];
      p.right_level = levels[r];
      p.left_clearance_cm = clearances[l];
      p.right_clearance_cm = clearances[r];
      p.name = std::string("step_over_left_") + levels[l] + "_right_" + levels[r];
      out.push_back(p);
    }
  return out;
}

Motion make_step_over_motion(const StepOverParams& p) {
  const int frames = StepOverTiming::frames;
  const double dt = StepOverTiming::frame_time_s;
  Motion m = make_rest_motion(demo_skeleton(), frames, dt);

  // Pelvis turn and tilt follow the swinging leg: it pitches forward with the lift and
  // turns the swinging side forward a little.
  auto pelvis = [&](double t) {
    const FootPlan l = plan_foot(true, p.left_clearance_cm, t),
                   r = plan_foot(false, p.right_clearance_cm, t);
    return Quaterniond(rot_y(-6 * l.swing + 6 * r.swing) *
                       rot_x(4 + 8 * std::max(l.swing, r.swing)));
  };

  // Root height: standing, lowered where needed so both legs reach their ankles.
  const double standing_cm = DemoBody::hips_height_cm - 1;
  std::vector<double> cap;
  for (int f = 0; f < frames; ++f) {
    const double t = f * dt;
    double c = standing_cm;
    const Quaterniond q = pelvis(t);
    for (bool left : {true, false}) {
      const FootPlan foot = plan_foot(left, left ? p.left_clearance_cm : p.right_clearance_cm, t);
      c = std::min(c, max_root_height_for_ankle(root_xz(t), q, left ? Side::left : Side::right,
                                                foot.ankle_cm));
    }
    cap.push_back(c);
  }
  const std::vector<double> height = smooth_under_cap(cap, 4);

  for (int f = 0; f < frames; ++f) {
    const double t = f * dt;
    const FootPlan l = plan_foot(true, p.left_clearance_cm, t);
    const FootPlan r = plan_foot(false, p.right_clearance_cm, t);
    const Quaterniond q = pelvis(t);
    Vector3d root = root_xz(t);
    root.y() = height[f];
    set_root_pose(m, f, root, q);
    // The torso leans over the lifted leg and straightens the pelvis' turn; the head looks
    // down toward the obstacle while a foot is over it.
    const double lift = std::max(l.swing, r.swing);
    m.rotation(f, dj::spine) = rot_y(4 * l.swing - 4 * r.swing) * rot_x(3 * lift);
    m.rotation(f, dj::chest) = rot_y(4 * l.swing - 4 * r.swing) * rot_x(2 * lift);
    m.rotation(f, dj::neck) = rot_x(10 * lift);
    m.rotation(f, dj::head) = rot_x(8 * lift);
    // Knees bend forward. The trailing (right) leg lifts its foot behind the hip, so its knee
    // opens outward (hip abduction) instead of kicking the shin back.
    const Vector3d forward = q * Vector3d::UnitZ();
    pose_leg(m, f, Side::left, l.ankle_cm, l.orientation,
             (forward + Vector3d(0.3 * l.swing, 0, 0)).normalized());
    pose_leg(m, f, Side::right, r.ankle_cm, r.orientation,
             (forward + Vector3d(-1.5 * r.swing, 0, 0)).normalized());
    // Arms: held a little out for balance, the arm opposite the swinging leg forward.
    const double balance = 10 * lift;
    m.rotation(f, dj::left_upper_arm) = rot_z(5 + balance) * rot_x(-15 * r.swing + 10 * l.swing);
    m.rotation(f, dj::right_upper_arm) = rot_z(-5 - balance) * rot_x(-15 * l.swing + 10 * r.swing);
    m.rotation(f, dj::left_forearm) = rot_x(-10 - 15 * lift);
    m.rotation(f, dj::right_forearm) = rot_x(-10 - 15 * lift);
  }
  return m;
}

}  // namespace manimo
