#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/demo/demo_skeleton.h"
#include "core/demo/demo_walk.h"
#include "core/motion/kinematics.h"

using namespace manimo;
namespace dj = demo_joint;

namespace {
// Stance phases as the generator schedules them (walk_foot_in_stance). For each contiguous
// run of stance frames: how far the ankle and the toe move away from where they were at the
// run's first frame, and how far the foot is from flat on the ground.
struct ContactStats {
  int runs = 0;
  double max_slide_cm = 0;
  double max_off_ground_cm = 0;  // |toe y| and |ankle y - ankle height| during stance
  double mean_x_cm = 0;          // mean ankle x over stance frames
};

ContactStats contact_stats(const Motion& m, const WalkParams& p, bool left) {
  const int foot = left ? dj::left_foot : dj::right_foot;
  ContactStats st;
  bool in_run = false;
  Eigen::Vector3d ankle0 = Eigen::Vector3d::Zero(), toe0 = Eigen::Vector3d::Zero();
  int frames = 0;
  for (int f = 0; f < m.frame_count; ++f) {
    const bool stance = walk_foot_in_stance(p, left, f * m.frame_time_s);
    const WorldPose pose = forward_kinematics(m, f);
    const Eigen::Vector3d ankle = pose.positions[foot], toe = pose.end_sites[foot];
    if (stance && !in_run) {
      ++st.runs;
      ankle0 = ankle;
      toe0 = toe;
    }
    if (stance) {
      st.max_slide_cm = std::max({st.max_slide_cm, (ankle - ankle0).norm(), (toe - toe0).norm()});
      st.max_off_ground_cm = std::max({st.max_off_ground_cm, std::abs(toe.y()),
                                       std::abs(ankle.y() - DemoBody::ankle_height_cm)});
      st.mean_x_cm += ankle.x();
      ++frames;
    }
    in_run = stance;
  }
  if (frames > 0) st.mean_x_cm /= frames;
  return st;
}

double range_of(const std::vector<double>& v) {
  return *std::max_element(v.begin(), v.end()) - *std::min_element(v.begin(), v.end());
}
}  // namespace

TEST_CASE("walks: 3 styles x 4 variations, several cycles, root moving along +Z") {
  const auto set = demo_walk_set();
  REQUIRE(set.size() == 12);
  int per_style[3] = {0, 0, 0};
  for (const WalkParams& p : set) {
    ++per_style[static_cast<int>(p.style)];
    const Motion m = make_walk_motion(p);
    CHECK(m.fps() == doctest::Approx(60));
    CHECK(m.frame_count == static_cast<int>(std::lround(4 * p.cycle_s() * 60)));
    // A whole number of frames per cycle: frame k and frame k + cycle are the same pose,
    // moved forward by one stride.
    const double cycle_frames = p.cycle_s() * 60;
    REQUIRE(std::abs(cycle_frames - std::round(cycle_frames)) < 1e-9);
    const int n = static_cast<int>(std::lround(cycle_frames));
    for (int f = 0; f + n < m.frame_count; f += 7) {
      const WorldPose a = forward_kinematics(m, f), b = forward_kinematics(m, f + n);
      for (int j = 0; j < m.joint_count(); ++j)
        CHECK((b.positions[j] - a.positions[j] - Eigen::Vector3d(0, 0, p.stride_cm)).norm() < 1e-6);
    }
    const double dz =
        m.translation(m.frame_count - 1, dj::hips).z() - m.translation(0, dj::hips).z();
    CHECK(dz / ((m.frame_count - 1) * m.frame_time_s) == doctest::Approx(p.speed_cm_s));
  }
  CHECK(per_style[0] == 4);
  CHECK(per_style[1] == 4);
  CHECK(per_style[2] == 4);
}

TEST_CASE("walks: the stance foot stays planted (slides < 1 cm) and lies flat on the ground") {
  double worst = 0, worst_ground = 0;
  for (const WalkParams& p : demo_walk_set()) {
    const Motion m = make_walk_motion(p);
    for (bool left : {true, false}) {
      const ContactStats st = contact_stats(m, p, left);
      // 4 cycles: 4 or 5 stance phases per foot (the clip may cut one at each end).
      CHECK_MESSAGE(st.runs >= 4, p.name);
      CHECK_MESSAGE(st.runs <= 5, p.name);
      CHECK_MESSAGE(st.max_slide_cm < 1.0, p.name);
      CHECK_MESSAGE(st.max_off_ground_cm < 0.5, p.name);
      worst = std::max(worst, st.max_slide_cm);
      worst_ground = std::max(worst_ground, st.max_off_ground_cm);
    }
    // Outside stance the foot is off the ground: from the second swing frame on, the toe
    // is up (the first may sit exactly at toe-off).
    int low_swing_frames = 0;
    for (int f = 1; f < m.frame_count; ++f)
      if (!walk_foot_in_stance(p, true, f * m.frame_time_s) &&
          !walk_foot_in_stance(p, true, (f - 1) * m.frame_time_s) &&
          forward_kinematics(m, f).end_sites[dj::left_foot].y() < 0.05)
        ++low_swing_frames;
    CHECK_MESSAGE(low_swing_frames == 0, p.name);
  }
  std::printf("walk: max stance-foot slide over 12 clips %.3e cm (foot off ground %.3e cm)\n",
              worst, worst_ground);
}

TEST_CASE("walks: style traits (catwalk crosses the midline and sways more; big arm swing)") {
  const auto set = demo_walk_set();
  auto find = [&](const std::string& name) {
    for (const WalkParams& p : set)
      if (p.name == name) return p;
    FAIL("no clip " << name);
    return set[0];
  };
  const Motion normal = make_walk_motion(find("walk_normal_1"));
  const Motion arms = make_walk_motion(find("walk_big_arm_swing_1"));
  const Motion cat = make_walk_motion(find("walk_catwalk_1"));
  // Catwalk: the left foot lands right of the midline (x < 0), the right foot left of it.
  CHECK(contact_stats(cat, find("walk_catwalk_1"), true).mean_x_cm < 0);
  CHECK(contact_stats(cat, find("walk_catwalk_1"), false).mean_x_cm > 0);
  CHECK(contact_stats(normal, find("walk_normal_1"), true).mean_x_cm > 5);
  CHECK(contact_stats(normal, find("walk_normal_1"), false).mean_x_cm < -5);
  auto sway = [](const Motion& m) {
    std::vector<double> x;
    for (int f = 0; f < m.frame_count; ++f) x.push_back(m.translation(f, dj::hips).x());
    return range_of(x);
  };
  CHECK(sway(cat) > 1.8 * sway(normal));
  // Arm swing: the forward-back range of the right wrist relative to the root.
  auto wrist_range = [](const Motion& m) {
    std::vector<double> z;
    for (int f = 0; f < m.frame_count; ++f) {
      const WorldPose p = forward_kinematics(m, f);
      z.push_back(p.positions[dj::right_hand].z() - p.positions[dj::hips].z());
    }
    return range_of(z);
  };
  CHECK(wrist_range(arms) > 1.8 * wrist_range(normal));
  std::printf(
      "walk: root sway normal %.1f cm, catwalk %.1f cm; wrist swing normal %.1f cm, big %.1f cm\n",
      sway(normal), sway(cat), wrist_range(normal), wrist_range(arms));
}

TEST_CASE("walks: the swing foot clears the ground and the root bobs only a few cm") {
  for (const WalkParams& p : demo_walk_set()) {
    const Motion m = make_walk_motion(p);
    double min_toe = 1e9;
    std::vector<double> y;
    for (int f = 0; f < m.frame_count; ++f) {
      const WorldPose pose = forward_kinematics(m, f);
      min_toe = std::min(
          {min_toe, pose.end_sites[dj::left_foot].y(), pose.end_sites[dj::right_foot].y()});
      y.push_back(m.translation(f, dj::hips).y());
    }
    CHECK_MESSAGE(min_toe > -0.5, p.name);
    CHECK_MESSAGE(range_of(y) < 8, p.name);
    std::printf("%-22s cycle %.3f s  frames %d  root height %.1f..%.1f cm\n", p.name.c_str(),
                p.cycle_s(), m.frame_count, *std::min_element(y.begin(), y.end()),
                *std::max_element(y.begin(), y.end()));
  }
}
