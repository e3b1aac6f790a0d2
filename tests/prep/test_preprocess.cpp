#include <doctest/doctest.h>

#include <cmath>

#include "core/prep/common_frame.h"
#include "core/prep/preprocess.h"
#include "synthetic_gait.h"

using namespace manimo;
using namespace manimo::test;

namespace {
// Five walks in five styles (swing amplitude), periods, directions, start points and phases.
std::vector<GaitParams> walk_params() {
  std::vector<GaitParams> ps;
  const double swings[] = {0.35, 0.40, 0.45, 0.50, 0.55};
  const double periods[] = {31.0, 36.0, 33.0, 30.0, 34.5};
  const double headings[] = {0.0, kPi, 0.4, -2.0, kPi - 0.1};
  for (int i = 0; i < 5; ++i) {
    GaitParams p;
    p.frames = 230 + 10 * i;
    p.swing_rad = swings[i];
    p.arm_swing_rad = 0.6 * swings[i];
    p.period_frames = periods[i];
    p.heading_rad = headings[i];
    p.start_xz = {100.0 * i - 200, 543.0 * (i % 2 ? -1 : 1)};
    p.phase_rad = 1.3 * i;
    p.ramp_frames = 45;
    ps.push_back(p);
  }
  return ps;
}

std::vector<SourceClip> walks(const std::vector<GaitParams>& ps) {
  std::vector<SourceClip> clips;
  for (size_t i = 0; i < ps.size(); ++i)
    clips.push_back({"walk_" + std::to_string(i), "walks/walk_" + std::to_string(i) + ".bvh",
                     make_gait(ps[i])});
  return clips;
}

BodyLayout layout_of(const PreparedSet& set) {
  BodyLayout b;
  b.body_root = set.body_root;
  b.forward_local = set.body_forward_local;
  return b;
}
}  // namespace

TEST_CASE("errors: too few clips, too short clips, different skeletons, bad length") {
  std::vector<SourceClip> clips = walks(walk_params());
  {
    std::vector<SourceClip> two(clips.begin(), clips.begin() + 2);
    const auto r = preprocess(two, {});
    REQUIRE_FALSE(r.ok());
    CHECK(r.error() == "preprocessing needs at least 3 clips, got 2");
  }
  {
    auto c = clips;
    c[2].motion = make_gait({});
    c[2].motion.frame_count = 1;
    c[2].motion.rotations.resize(c[2].motion.joint_count());
    c[2].motion.translations.resize(c[2].motion.joint_count());
    const auto r = preprocess(c, {});
    REQUIRE_FALSE(r.ok());
    CHECK(r.error() == "walks/walk_2.bvh: clip has 1 frame; preprocessing needs at least 2");
    c[2].motion = make_rest_motion(c[2].motion.skeleton(), 0, 1.0 / 30);
    c[2].file = "";
    const auto r0 = preprocess(c, {});
    REQUIRE_FALSE(r0.ok());
    CHECK(r0.error() == "walk_2: clip has 0 frames; preprocessing needs at least 2");
  }
  {
    auto c = clips;
    Skeleton s = c[3].motion.skeleton();
    s.joints[s.find("Toes_R")].name = "Toe_R";
    c[3].motion.set_skeleton(s);
    const auto r = preprocess(c, {});
    REQUIRE_FALSE(r.ok());
    CHECK(r.error() == "skeletons differ between walks/walk_0.bvh and walks/walk_3.bvh: joint " +
                           std::to_string(s.find("Toe_R")) +
                           " is 'Toes_R' in one and 'Toe_R' in the other");
  }
  {
    auto c = clips;
    Skeleton s = c[1].motion.skeleton();
    s.joints[s.find("Head")].parent = s.find("Hips");
    c[1].motion.set_skeleton(s);
    const auto r = preprocess(c, {});
    REQUIRE_FALSE(r.ok());
    CHECK(r.error() ==
          "skeletons differ between walks/walk_0.bvh and walks/walk_1.bvh: joint 'Head' has "
          "different parents");
  }
  {
    PreprocessOptions o;
    o.frames = 1;
    const auto r = preprocess(clips, o);
    REQUIRE_FALSE(r.ok());
    CHECK(r.error() == "the common length (--frames) must be at least 2, got 1");
  }
}

TEST_CASE("synthetic walks: one cycle each, same phase, medoid reference, common frame") {
  const std::vector<GaitParams> ps = walk_params();
  const std::vector<SourceClip> clips = walks(ps);
  std::vector<double> fractions;
  const auto r =
      preprocess(clips, {}, [&](double f, const std::string&) { fractions.push_back(f); });
  REQUIRE_MESSAGE(r.ok(), r.error());
  const PreparedSet& set = *r;
  CHECK(set.cyclic);
  CHECK(set.body_root == 1);
  CHECK(std::is_sorted(fractions.begin(), fractions.end()));
  CHECK(fractions.back() == doctest::Approx(1.0));
  // The medoid of five evenly spread styles is the middle one.
  CHECK(set.reference == 2);
  CHECK(std::abs(set.frames - 33) <= 1);
  CHECK(set.frame_time_s == doctest::Approx(1.0 / 30));
  const BodyLayout body = layout_of(set);
  const double ref_phase = gait_phase(ps[set.reference], set.clips[set.reference].cycle_begin);
  for (size_t i = 0; i < set.clips.size(); ++i) {
    const PreparedClip& c = set.clips[i];
    CAPTURE(i);
    CHECK(c.cut_cycle);
    CHECK(c.period_s * 30 == doctest::Approx(ps[i].period_frames).epsilon(0.02));
    CHECK(std::abs(c.cycle_end - c.cycle_begin - ps[i].period_frames) <= 1.0);
    CHECK(c.cycle_begin >= 45);  // outside the start ramp
    CHECK(c.cycle_end <= ps[i].frames - 45);
    REQUIRE(c.motion.frame_count == set.frames);
    // Every output frame shows the same gait phase as the reference's frame (DTW alignment).
    for (int k = 0; k < set.frames; ++k) {
      const double ref = gait_phase(ps[set.reference], set.clips[set.reference].warp[k]);
      const double mine = gait_phase(ps[i], c.warp[k]);
      CHECK(std::abs(std::remainder(mine - ref, 2 * kPi)) < 1.5 * 2 * kPi / 30);
    }
    CHECK(std::abs(std::remainder(gait_phase(ps[i], c.cycle_begin) - ref_phase, 2 * kPi)) <
          2 * kPi / 30);
    // Origin, facing +Z, walking along +Z, unit quaternions.
    const Eigen::Vector3d p0 = c.motion.translation(0, 1),
                          p1 = c.motion.translation(set.frames - 1, 1);
    CHECK(std::hypot(p0.x(), p0.z()) < 1e-9);
    CHECK(std::abs(clip_facing_rad(c.motion, body, true)) < 1e-9);
    CHECK(p1.z() > 0.9 * ps[i].speed_per_frame * (c.cycle_end - c.cycle_begin - 1));
    CHECK(std::abs(p1.x()) < 0.05 * p1.z());
    for (const auto& q : c.motion.rotations) CHECK(std::abs(q.norm() - 1) < 1e-12);
    // Hemisphere: each joint's quaternions agree in sign with the reference clip's frame 0.
    for (int j = 0; j < set.skeleton.joint_count(); ++j)
      CHECK(c.motion.rotation(0, j).dot(set.clips[set.reference].motion.rotation(0, j)) >= 0);
  }
}

TEST_CASE("--frames L resamples every clip to L frames keeping its own cycle's duration") {
  const std::vector<GaitParams> ps = walk_params();
  PreprocessOptions o;
  o.frames = 50;
  const auto r = preprocess(walks(ps), o);
  REQUIRE_MESSAGE(r.ok(), r.error());
  CHECK(r->frames == 50);
  const PreparedClip& ref = r->clips[r->reference];
  CHECK(r->frame_time_s * 50 == doctest::Approx((ref.cycle_end - ref.cycle_begin) / 30.0));
  for (const PreparedClip& c : r->clips) {
    CHECK(c.motion.frame_count == 50);
    // Each clip keeps its own cycle duration (30 fps sources).
    CHECK(c.motion.frame_time_s * 50 == doctest::Approx((c.cycle_end - c.cycle_begin) / 30.0));
    CHECK(c.warp.size() == 50u);
  }
}

TEST_CASE("CycleMode::None keeps whole clips; Auto keeps one-shot arm raises whole") {
  {
    PreprocessOptions o;
    o.cycle = CycleMode::None;
    const std::vector<GaitParams> ps = walk_params();
    const auto r = preprocess(walks(ps), o);
    REQUIRE_MESSAGE(r.ok(), r.error());
    CHECK_FALSE(r->cyclic);
    for (size_t i = 0; i < ps.size(); ++i) {
      CHECK_FALSE(r->clips[i].cut_cycle);
      CHECK(r->clips[i].cycle_begin == 0);
      CHECK(r->clips[i].cycle_end == ps[i].frames);
      CHECK(r->clips[i].warp.front() == 0.0);
      CHECK(r->clips[i].warp.back() == doctest::Approx(ps[i].frames - 1));
    }
    CHECK(r->frames == ps[r->reference].frames);
  }
  {
    std::vector<SourceClip> raises;
    const double heights[] = {1.6, 1.9, 2.2, 2.5};
    const int lengths[] = {60, 90, 75, 140};
    for (int i = 0; i < 4; ++i)
      raises.push_back({"raise_" + std::to_string(i), "",
                        make_arm_raise(lengths[i], heights[i], {50.0 * i, -30.0}, 1.5 * i)});
    const auto r = preprocess(raises, {});
    REQUIRE_MESSAGE(r.ok(), r.error());
    CHECK_FALSE(r->cyclic);
    const BodyLayout body = layout_of(*r);
    for (int i = 0; i < 4; ++i) {
      const PreparedClip& c = r->clips[i];
      CHECK_FALSE(c.cut_cycle);
      CHECK(c.cycle_end == lengths[i]);
      CHECK(c.motion.frame_count == r->frames);
      // One-shot clips face +Z over their first half second.
      CHECK(std::abs(clip_facing_rad(c.motion, body, false)) < 1e-9);
      CHECK(c.motion.translation(0, 1).x() == doctest::Approx(0.0));
    }
  }
}

TEST_CASE("prepare_like brings a new clip into a set the way preprocess did") {
  const std::vector<GaitParams> ps = walk_params();
  const std::vector<SourceClip> clips = walks(ps);
  const auto r = preprocess(clips, {});
  REQUIRE_MESSAGE(r.ok(), r.error());
  const PreparedSet& set = *r;
  const Motion& ref = set.clips[set.reference].motion;
  for (size_t i = 0; i < clips.size(); ++i) {
    CAPTURE(i);
    const auto p = prepare_like(clips[i], ref, set.body_root, set.body_forward_local, set.cyclic);
    REQUIRE_MESSAGE(p.ok(), p.error());
    const PreparedClip& a = set.clips[i];
    CHECK(p->cut_cycle);
    CHECK(p->cycle_begin == a.cycle_begin);
    CHECK(p->cycle_end == a.cycle_end);
    REQUIRE(p->motion.frame_count == set.frames);
    CHECK(p->motion.frame_time_s == doctest::Approx(a.motion.frame_time_s));
    double worst_warp = 0, worst_angle = 0;
    for (int k = 0; k < set.frames; ++k) {
      worst_warp = std::max(worst_warp, std::abs(p->warp[k] - a.warp[k]));
      for (int j = 0; j < set.skeleton.joint_count(); ++j) {
        worst_angle = std::max(worst_angle,
                               p->motion.rotation(k, j).angularDistance(a.motion.rotation(k, j)));
        CHECK(p->motion.rotation(k, j).dot(a.motion.rotation(k, j)) > 0);  // same hemispheres
      }
    }
    // The reference's own closing frame differs a little from its first frame, so the
    // alignments may differ by a fraction of a frame.
    CHECK(worst_warp < 1.0);
    CHECK(worst_angle < 0.1);
  }
  // A new take in another direction, with another phase and length.
  GaitParams extra = ps[1];
  extra.heading_rad = 1.0;
  extra.phase_rad = 0.3;
  extra.frames = 300;
  const auto p = prepare_like({"new", "new.bvh", make_gait(extra)}, ref, set.body_root,
                              set.body_forward_local, true);
  REQUIRE(p.ok());
  CHECK(p->cut_cycle);
  CHECK(p->period_s * 30 == doctest::Approx(extra.period_frames).epsilon(0.02));
  CHECK(std::hypot(p->motion.translation(0, 1).x(), p->motion.translation(0, 1).z()) < 1e-9);
  CHECK(p->motion.translation(set.frames - 1, 1).z() > 50);
  // Errors.
  Motion other = make_gait({});
  Skeleton renamed = other.skeleton();
  renamed.joints[renamed.find("Head")].name = "Skull";
  other.set_skeleton(std::move(renamed));
  const auto bad =
      prepare_like({"odd", "odd.bvh", other}, ref, set.body_root, set.body_forward_local, true);
  REQUIRE_FALSE(bad.ok());
  CHECK(bad.error() ==
        "odd.bvh: its skeleton differs from the set's: joint 3 is 'Head' in one and 'Skull' in the "
        "other");
  const auto empty = prepare_like({"e", "e.bvh", make_rest_motion(ref.skeleton(), 1, 1.0 / 30)},
                                  ref, 1, set.body_forward_local, true);
  REQUIRE_FALSE(empty.ok());
  CHECK(empty.error() == "e.bvh: clip has 1 frame; preprocessing needs at least 2");
}

TEST_CASE("without feet, cyclic clips are cut at the same phase by matching poses") {
  // A two-joint pendulum on a gently bobbing root: periodic, but no legs to give a phase.
  Skeleton s;
  const std::vector<Channel> rot = {Channel::Zrotation, Channel::Xrotation, Channel::Yrotation};
  s.joints.push_back({"root",
                      -1,
                      {0, 100, 0},
                      {Channel::Xposition, Channel::Yposition, Channel::Zposition,
                       Channel::Zrotation, Channel::Xrotation, Channel::Yrotation},
                      false,
                      "",
                      {0, 0, 0}});
  s.joints.push_back({"arm", 0, {0, -30, 0}, rot, false, "", {0, 0, 0}});
  s.joints.push_back({"hand", 1, {0, -30, 0}, rot, true, "", {0, -10, 0}});
  const double periods[] = {40.0, 44.0, 37.0, 42.0};
  const double phases[] = {0.0, 2.0, 4.0, 5.5};
  std::vector<SourceClip> clips;
  for (int i = 0; i < 4; ++i) {
    Motion m = make_rest_motion(s, 200, 1.0 / 30);
    for (int f = 0; f < m.frame_count; ++f) {
      const double th = 2 * kPi * f / periods[i] + phases[i];
      m.translation(f, 0) = {0, 100 + std::sin(2 * th), 0};
      m.rotation(f, 1) =
          Eigen::Quaterniond(Eigen::AngleAxisd(0.6 * std::sin(th), Eigen::Vector3d::UnitX()));
      m.rotation(f, 2) =
          Eigen::Quaterniond(Eigen::AngleAxisd(0.4 * std::sin(th + 1.2), Eigen::Vector3d::UnitX()));
    }
    clips.push_back({"p" + std::to_string(i), "", m});
  }
  const auto r = preprocess(clips, {});
  REQUIRE_MESSAGE(r.ok(), r.error());
  CHECK(r->cyclic);
  auto phase_at = [&](int i, double frame) { return 2 * kPi * frame / periods[i] + phases[i]; };
  const double first = phase_at(0, r->clips[0].cycle_begin);
  for (int i = 0; i < 4; ++i) {
    CAPTURE(i);
    const PreparedClip& c = r->clips[i];
    CHECK(c.cut_cycle);
    CHECK(c.period_s * 30 == doctest::Approx(periods[i]).epsilon(0.02));
    // Same phase to within about a frame of each clip's period.
    CHECK(std::abs(std::remainder(phase_at(i, c.cycle_begin) - first, 2 * kPi)) <=
          1.5 * 2 * kPi / periods[i]);
  }
}

TEST_CASE("preprocess stops in whichever stage the cancel flag is raised") {
  const std::vector<SourceClip> clips = walks(walk_params());
  for (const char* stage : {"analysing the skeleton", "finding cycles", "time warping"}) {
    std::atomic<bool> cancel{false};
    PreprocessOptions o;
    o.cancel = &cancel;
    std::vector<std::string> after;  // stages reported once cancelled
    const auto r = preprocess(clips, o, [&](double, const std::string& s) {
      if (cancel) after.push_back(s);
      if (s == stage) cancel = true;
    });
    REQUIRE_FALSE(r.ok());
    CHECK(r.error() == std::string(kCancelledError));
    CHECK(after.empty());  // it stopped before the next stage began
  }
}
