// Preprocessing on the real Bandai clips (skipped when ../shared/data/bandai is absent):
// periods, phase, common frame, loop closure and speed on the 35 walks; runs; hand raises.
#include <doctest/doctest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <map>
#include <numeric>

#include "core/bvh/bvh.h"
#include "core/motion/kinematics.h"
#include "core/motion/pose_distance.h"
#include "core/prep/common_frame.h"
#include "core/prep/cycle.h"
#include "core/prep/preprocess.h"
#include "read_clips.h"
#include "test_support.h"

using namespace manimo;

namespace {
using Clock = std::chrono::steady_clock;

std::vector<SourceClip> load(const std::string& contains) {
  return test::read_clips(test::bandai_files(contains));
}

struct Timed {
  Result<PreparedSet> set;
  std::vector<std::pair<std::string, double>> stages;  // stage, seconds spent in it
  double total_s = 0;
};

Timed timed_preprocess(const std::vector<SourceClip>& clips, const PreprocessOptions& options) {
  std::vector<std::pair<std::string, double>> stages;
  auto t0 = Clock::now();
  auto last = t0;
  std::string current;
  auto progress = [&](double, const std::string& stage) {
    if (stage == current) return;
    const auto now = Clock::now();
    if (!current.empty())
      stages.push_back({current, std::chrono::duration<double>(now - last).count()});
    current = stage;
    last = now;
  };
  Result<PreparedSet> set = preprocess(clips, options, progress);
  const auto now = Clock::now();
  stages.push_back({current, std::chrono::duration<double>(now - last).count()});
  return {std::move(set), stages, std::chrono::duration<double>(now - t0).count()};
}

double stat(std::vector<double> v, double p) {
  std::sort(v.begin(), v.end());
  return v[static_cast<size_t>(p * (v.size() - 1) + 0.5)];
}
}  // namespace

TEST_CASE(
    "Bandai walks: one steady gait cycle each, aligned to the medoid, at the origin facing +Z") {
  MANIMO_REQUIRE_BANDAI(dir);
  const std::vector<SourceClip> clips = load("_walk_");
  REQUIRE(clips.size() == 35);
  const Timed run = timed_preprocess(clips, {});
  REQUIRE_MESSAGE(run.set.ok(), run.set.error());
  const PreparedSet& set = *run.set;
  for (const auto& [stage, s] : run.stages)
    MESSAGE("stage '" << stage << "': " << s * 1e3 << " ms");
  MESSAGE("preprocess total: " << run.total_s * 1e3 << " ms; L = " << set.frames << ", reference "
                               << set.clips[set.reference].name);
  for (const std::string& n : set.notes) MESSAGE("note: " << n);
  CHECK(run.total_s < 1.0);

  CHECK(set.cyclic);
  CHECK(set.body_root == set.skeleton.find("Hips"));
  CHECK(set.frames >= 30);
  CHECK(set.frames <= 36);
  std::vector<double> periods;
  for (const PreparedClip& c : set.clips) {
    CAPTURE(c.name);
    CHECK(c.cut_cycle);
    periods.push_back(c.period_s);
    // Gait cycles of these walks last about 1.0-1.2 s.
    CHECK(c.period_s >= 0.95);
    CHECK(c.period_s <= 1.25);
    CHECK(c.cycle_end - c.cycle_begin == doctest::Approx(c.period_s * 30).epsilon(0.1));
  }
  MESSAGE("periods: min " << stat(periods, 0) << " s, median " << stat(periods, 0.5) << " s, max "
                          << stat(periods, 1) << " s");

  const std::vector<double> weights = pose_joint_weights(set.skeleton, set.body_root);
  BodyLayout body;
  body.body_root = set.body_root;
  body.forward_local = set.body_forward_local;
  body.left_foot = set.skeleton.find("Toes_L");
  body.right_foot = set.skeleton.find("Toes_R");
  double worst_travel_deg = 0, worst_start_cm = 0, worst_unit = 0, worst_closure = 0;
  for (const PreparedClip& c : set.clips) {
    CAPTURE(c.name);
    const Motion& m = c.motion;
    REQUIRE(m.frame_count == set.frames);
    REQUIRE(c.warp.size() == static_cast<size_t>(set.frames));
    for (const auto& q : m.rotations) worst_unit = std::max(worst_unit, std::abs(q.norm() - 1));
    // Warp: monotonic and inside the kept cycle (its closing frame included).
    for (int k = 1; k < set.frames; ++k) CHECK(c.warp[k] >= c.warp[k - 1]);
    CHECK(c.warp.front() == doctest::Approx(c.cycle_begin));
    CHECK(c.warp.back() <= c.cycle_end);
    // Start at the origin, facing +Z on average over the cycle, travelling along +Z.
    const Eigen::Vector3d p0 = m.translation(0, set.body_root),
                          p1 = m.translation(m.frame_count - 1, set.body_root);
    worst_start_cm = std::max(worst_start_cm, std::hypot(p0.x(), p0.z()));
    CHECK(std::abs(clip_facing_rad(m, body, true)) < 1e-9);
    const double travel_deg = std::atan2(p1.x() - p0.x(), p1.z() - p0.z()) * 180 / 3.14159265358979;
    worst_travel_deg = std::max(worst_travel_deg, std::abs(travel_deg));
    CHECK(p1.z() - p0.z() > 50.0);  // one cycle is two steps, about a metre
    // Phase: the left toe is (nearly) at its furthest ahead of the right one at frame 0.
    const std::vector<double> g = gait_phase_signal(m, body);
    const double g_max = *std::max_element(g.begin(), g.end()),
                 g_min = *std::min_element(g.begin(), g.end());
    CHECK(g[0] > g_max - 0.1 * (g_max - g_min));
    // The cycle loops: last frame -> first frame is a step like any other.
    const PoseTrack t = make_pose_track(m, weights, hemisphere_references(m, 0), 0, m.frame_count);
    std::vector<double> steps;
    for (int f = 0; f + 1 < m.frame_count; ++f)
      steps.push_back(std::sqrt(pose_distance_sq(t, f, t, f + 1)));
    const double wrap = std::sqrt(pose_distance_sq(t, m.frame_count - 1, t, 0));
    // The loop's seam (last frame -> first) is about as big as a frame step...
    CHECK(wrap < 3.0 * stat(steps, 0.5));
    // ...because the source cycle returns to its start pose: the source frame cycle_end
    // (the next cycle's first) is within about one median frame step of frame cycle_begin.
    const Motion& src = clips[&c - set.clips.data()].motion;
    const PoseTrack st =
        make_pose_track(src, weights, hemisphere_references(src, 0), 0, src.frame_count);
    std::vector<double> src_steps;
    for (int f = c.cycle_begin; f < c.cycle_end; ++f)
      src_steps.push_back(std::sqrt(pose_distance_sq(st, f, st, f + 1)));
    const double closure = std::sqrt(pose_distance_sq(st, c.cycle_begin, st, c.cycle_end));
    worst_closure = std::max(worst_closure, closure / stat(src_steps, 0.5));
    CHECK(closure < 1.5 * stat(src_steps, 0.5));
  }
  MESSAGE("worst start offset " << worst_start_cm << " cm, worst travel direction "
                                << worst_travel_deg << " deg off +Z, worst |q| - 1 " << worst_unit
                                << ", worst source loop closure " << worst_closure
                                << " median frame steps");
  CHECK(worst_start_cm < 1e-6);

  // Out-of-sample preparation against the set's reference agrees with the set's own.
  const Motion& ref = set.clips[set.reference].motion;
  double worst_warp = 0, sum_warp = 0;
  for (size_t i = 0; i < clips.size(); ++i) {
    const auto p = prepare_like(clips[i], ref, set.body_root, set.body_forward_local, true);
    REQUIRE(p.ok());
    CHECK(p->cycle_begin == set.clips[i].cycle_begin);
    CHECK(p->cycle_end == set.clips[i].cycle_end);
    for (int k = 0; k < set.frames; ++k) {
      const double d = std::abs(p->warp[k] - set.clips[i].warp[k]);
      worst_warp = std::max(worst_warp, d);
      sum_warp += d;
    }
  }
  const double mean_warp = sum_warp / (clips.size() * set.frames);
  MESSAGE("prepare_like vs preprocess: warp difference mean " << mean_warp << ", worst "
                                                              << worst_warp << " frames");
  // DTW paths may take a different step here and there (the two references differ in their
  // closing frame), but not drift.
  CHECK(mean_warp < 0.2);
  CHECK(worst_warp <= 2.5);
  CHECK(worst_travel_deg < 8.0);  // measured: 6.0 (an exhausted walker drifts sideways)
  CHECK(worst_unit < 1e-9);
}

TEST_CASE("Bandai runs: one cycle each; hand raises: kept whole") {
  MANIMO_REQUIRE_BANDAI(dir);
  {
    const std::vector<SourceClip> runs = load("_run_");
    REQUIRE(runs.size() == 22);
    const Timed run = timed_preprocess(runs, {});
    REQUIRE_MESSAGE(run.set.ok(), run.set.error());
    const PreparedSet& set = *run.set;
    std::vector<double> periods;
    for (const PreparedClip& c : set.clips) {
      CAPTURE(c.name);
      CHECK(c.cut_cycle);
      periods.push_back(c.period_s);
      // Running gait cycles: about 0.7-0.9 s (21.7-27.6 frames measured).
      CHECK(c.period_s > 0.6);
      CHECK(c.period_s < 1.0);
    }
    for (const std::string& n : set.notes) MESSAGE("note: " << n);
    MESSAGE("runs: " << run.total_s * 1e3 << " ms; periods min " << stat(periods, 0) << " median "
                     << stat(periods, 0.5) << " max " << stat(periods, 1)
                     << " s; L = " << set.frames);
  }
  {
    const std::vector<SourceClip> raises = load("_raise-up-right-hand_");
    REQUIRE(raises.size() == 35);
    const Timed run = timed_preprocess(raises, {});
    REQUIRE_MESSAGE(run.set.ok(), run.set.error());
    const PreparedSet& set = *run.set;
    CHECK_FALSE(set.cyclic);
    for (size_t i = 0; i < set.clips.size(); ++i) {
      const PreparedClip& c = set.clips[i];
      CHECK_FALSE(c.cut_cycle);
      CHECK(c.cycle_begin == 0);
      CHECK(c.cycle_end == raises[i].motion.frame_count);
      CHECK(c.motion.frame_count == set.frames);
    }
    for (const std::string& n : set.notes) MESSAGE("note: " << n);
    MESSAGE("hand raises: " << run.total_s * 1e3 << " ms; L = " << set.frames);
  }
}
