#include <doctest/doctest.h>

#include <cmath>

#include "core/prep/cycle.h"
#include "synthetic_gait.h"

using namespace manimo;
using namespace manimo::test;

namespace {
struct Analysed {
  Motion motion;
  BodyLayout body;
  PoseTrack track;
};

Analysed analyse(const Motion& m) {
  Analysed a{m, analyse_body({&m}), {}};
  const auto w = pose_joint_weights(m.skeleton(), a.body.body_root);
  a.track = make_pose_track(m, w, hemisphere_references(m, 0), 0, m.frame_count);
  return a;
}
}  // namespace

TEST_CASE("body analysis finds Hips under the static root, the toes, and forward") {
  const Analysed a = analyse(make_gait({}));
  const Skeleton& s = a.motion.skeleton();
  CHECK(a.body.body_root == s.find("Hips"));
  CHECK(a.body.left_foot == s.find("Toes_L"));
  CHECK(a.body.right_foot == s.find("Toes_R"));
  // The body's forward in the tilted Hips frame is hips_base()^-1 * Z. A walking set refines
  // the hips' forward by its mean travel direction (here the same up to the pelvis sway).
  const Eigen::Vector3d expected = hips_base().conjugate() * Eigen::Vector3d::UnitZ();
  CHECK(a.body.forward_source == "hips+travel");
  CHECK((a.body.forward_local - expected).norm() < 0.01);
  // Standing still, only the hips say where forward is: exactly.
  const Analysed still = analyse(make_arm_raise(60, 1.0, {30, -40}, 2.0));
  CHECK(still.body.forward_source == "hips");
  CHECK((still.body.forward_local - expected).norm() < 1e-9);
}

TEST_CASE("without side names the forward axis comes from the travel direction") {
  GaitParams p;
  p.side_names = false;
  p.heading_rad = 0.7;
  const Analysed a = analyse(make_gait(p));
  CHECK(a.body.forward_source == "travel");
  const Eigen::Vector3d expected = hips_base().conjugate() * Eigen::Vector3d::UnitZ();
  CHECK((a.body.forward_local - expected).norm() < 0.05);
  // Left is decided by geometry: "UpperLegA" is on the body's +X side.
  CHECK(a.body.left_foot == a.motion.skeleton().find("ToesA"));
}

TEST_CASE("period of a synthetic gait is found to a fraction of a frame") {
  for (double period : {24.0, 27.7, 33.0, 35.5}) {  // 27.7: twice it is nearly whole (55.4)
    GaitParams p;
    p.period_frames = period;
    p.frames = 300;
    const Analysed a = analyse(make_gait(p));
    const CycleSearch c = find_cycle(a.motion, a.body, a.track);
    CAPTURE(period);
    CHECK(c.cyclic);
    CHECK(c.period_frames == doctest::Approx(period).epsilon(0.02));
    CHECK(c.self_similarity < 0.05);
    CHECK(c.phase_from_feet);
  }
}

TEST_CASE("the cut cycle starts at left-foot-ahead, lies in the steady part and loops") {
  GaitParams p;
  p.frames = 260;
  p.ramp_frames = 60;
  p.phase_rad = 1.1;
  const Analysed a = analyse(make_gait(p));
  const CycleSearch c = find_cycle(a.motion, a.body, a.track);
  REQUIRE(c.cyclic);
  // Steady part: frames [60, 199]; the cycle must not touch the ramps.
  CHECK(c.begin >= 60);
  CHECK(c.end <= 199);
  // Length: one period (33 frames) +- 1.
  CHECK(std::abs(c.end - c.begin - 33) <= 1);
  // Phase: the left toe is furthest ahead of the right one at the start.
  const std::vector<double> g = gait_phase_signal(a.motion, a.body);
  CHECK(g[c.begin] >= g[c.begin - 1]);
  CHECK(g[c.begin] >= g[c.begin + 1]);
  // The model's toes lead most near sin(phase) = 1 (knee and ankle shift it a little).
  const double th = std::remainder(gait_phase(p, c.begin) - kPi / 2, 2 * kPi);
  CHECK(std::abs(th) < 0.5);
  // The loop closes: the frame after the cycle is as close to the first as neighbours are.
  const double closing = std::sqrt(pose_distance_sq(a.track, c.begin, a.track, c.end));
  const double neighbour = std::sqrt(pose_distance_sq(a.track, c.begin, a.track, c.begin + 1));
  CHECK(closing < 0.5 * neighbour);
}

TEST_CASE("clips with different start phases are cut at the same gait phase") {
  double first_phase = 0;
  for (double phase : {0.0, 1.3, 2.9, 4.4}) {
    GaitParams p;
    p.phase_rad = phase;
    p.period_frames = 33.0;
    const Analysed a = analyse(make_gait(p));
    const CycleSearch c = find_cycle(a.motion, a.body, a.track);
    REQUIRE(c.cyclic);
    const double th = gait_phase(p, c.begin);
    if (phase == 0.0) first_phase = th;
    CAPTURE(phase);
    // Same phase to within one frame (integer start frames).
    CHECK(std::abs(std::remainder(th - first_phase, 2 * kPi)) <= 2 * kPi / 33 + 1e-9);
  }
}

TEST_CASE("a clip that starts from standstill gets its cycle from the middle") {
  GaitParams p;
  p.frames = 400;
  p.ramp_frames = 90;
  const Analysed a = analyse(make_gait(p));
  const std::vector<char> steady = steady_frames(a.motion, a.body.body_root);
  CHECK_FALSE(steady[5]);
  CHECK(steady[200]);
  CHECK_FALSE(steady[395]);
  const CycleSearch c = find_cycle(a.motion, a.body, a.track);
  REQUIRE(c.cyclic);
  CHECK(std::abs(0.5 * (c.begin + c.end) - 200) < 33);
}

TEST_CASE("a one-shot arm raise is not cyclic") {
  const Analysed a = analyse(make_arm_raise(120, 2.0));
  const CycleSearch c = find_cycle(a.motion, a.body, a.track);
  CHECK_FALSE(c.cyclic);
  CHECK_FALSE(c.reason.empty());
  const Analysed short_clip = analyse(make_arm_raise(20, 2.0));
  const CycleSearch c2 = find_cycle(short_clip.motion, short_clip.body, short_clip.track);
  CHECK_FALSE(c2.cyclic);
  CHECK(c2.reason.find("too short") != std::string::npos);
}

TEST_CASE("period curve has its minimum at the period and not at half of it") {
  GaitParams p;
  p.ramp_frames = 0;
  const Analysed a = analyse(make_gait(p));
  const std::vector<char> all(a.motion.frame_count, 1);
  const std::vector<double> d = period_curve(a.track, all, 10, 70);
  // Lag 33 (index 23) is near zero; half the period (16 or 17) is a poor match.
  CHECK(d[23] < 0.01 * d[7]);
  CHECK(d[23] <= d[22]);
  CHECK(d[23] <= d[24]);
}
