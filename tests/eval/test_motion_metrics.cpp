// The yardsticks of `manimo eval` (core/eval/motion_metrics.h) on analytic motions.
#include <doctest/doctest.h>

#include <cmath>

#include "core/eval/motion_metrics.h"
#include "core/prep/time_warp.h"
#include "synthetic_gait.h"

using namespace manimo;

namespace {
BodyRoot gait_body(const Motion& m) {
  // Heading = yaw of the Hips orientation times its local forward axis (body +Z).
  return BodyRoot(m.skeleton().find("Hips"),
                  test::hips_base().conjugate() * Eigen::Vector3d::UnitZ());
}
test::GaitParams steady() {
  test::GaitParams p;
  p.frames = 200;
  p.ramp_frames = 0;
  return p;
}
}  // namespace

TEST_CASE("a stretch of a clip matches the clip with zero error, wherever and however it faces") {
  const test::GaitParams p = steady();
  const Motion whole = test::make_gait(p);
  std::vector<double> frames;
  for (int k = 0; k < 33; ++k) frames.push_back(50 + k);
  const Motion part = resample_motion(whole, frames, whole.frame_time_s);
  test::GaitParams turned = p;
  turned.heading_rad = 1.9;
  turned.start_xz = {300, -120};
  const Motion elsewhere = test::make_gait(turned);
  const BodyRoot body = gait_body(whole);
  const JointErrorMatch m = subsequence_joint_error(body_frame_positions(part, body),
                                                    body_frame_positions(elsewhere, body), false);
  CHECK(m.error < 1e-6);
  CHECK((m.target_begin - 50) % 33 == 0);
  CHECK(m.target_end - m.target_begin == 32);
}

TEST_CASE("a different style has a larger error than the same style") {
  test::GaitParams a = steady(), b = steady();
  b.swing_rad = 0.6;
  const Motion ma = test::make_gait(a), mb = test::make_gait(b);
  std::vector<double> frames;
  for (int k = 0; k < 33; ++k) frames.push_back(20 + k);
  const BodyRoot body = gait_body(ma);
  const BodyFramePositions cycle =
      body_frame_positions(resample_motion(ma, frames, ma.frame_time_s), body);
  const double same = subsequence_joint_error(cycle, body_frame_positions(ma, body), true).error;
  const double other = subsequence_joint_error(cycle, body_frame_positions(mb, body), true).error;
  CHECK(same < 1e-6);
  CHECK(other > 1.0);  // cm: the legs swing 0.15 rad more
}

TEST_CASE("warp rate: frozen and skipped steps against the mean step") {
  const WarpRate even = warp_rate({0, 1, 2, 3, 4}, 5);
  CHECK(even.mean_step == doctest::Approx(1));
  CHECK(even.frozen == 0);
  CHECK(even.skipped == 0);
  CHECK(even.min_ratio == doctest::Approx(1));
  const WarpRate stairs = warp_rate({0, 0, 2, 2, 4, 4}, -1);  // mean 0.8
  CHECK(stairs.frozen == 3);
  CHECK(stairs.skipped == 2);
  CHECK(stairs.max_ratio == doctest::Approx(2.5));
}

TEST_CASE("acceleration, speed, seam and skating of a steady analytic walk") {
  const Motion m = test::make_gait(steady());
  const BodyRoot body = gait_body(m);
  // 4 cm per frame at 30 fps along +Z.
  CHECK(root_speed(m, body, 10, 76) == doctest::Approx(120.0).epsilon(1e-6));
  // A loop of exactly one period closes seamlessly.
  const BodyFramePositions cycle = body_frame_positions(m, body, 33, 66);
  CHECK(loop_seam_ratio(cycle) == doctest::Approx(1.0).epsilon(0.05));
  // Resampling at half speed (every frame shown twice) quadruples nothing but halves the
  // steps; holding frames makes the acceleration jump instead.
  std::vector<double> held;
  for (int k = 0; k < 66; ++k) held.push_back(33 + (k / 2) * 1.0);
  const Motion frozen = resample_motion(m, held, m.frame_time_s);
  const double smooth_acc = mean_joint_acceleration(cycle, m.frame_time_s, true);
  const double held_acc =
      mean_joint_acceleration(body_frame_positions(frozen, body), m.frame_time_s, false);
  CHECK(smooth_acc > 0);
  CHECK(held_acc > 1.5 * smooth_acc);
  CHECK(mean_world_joint_acceleration(m, body, 33, 66, true) > 0);
  // The synthetic feet slide (no contact model), so skating is positive but finite.
  const int toe = m.skeleton().find("Toes_L");
  const double skate = foot_skating_speed(m, toe, 0, m.frame_count);
  CHECK(std::isfinite(skate));
  CHECK(foot_skating_speed(m, -1, 0, m.frame_count) == 0);
}
