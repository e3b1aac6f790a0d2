#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/demo/demo_skeleton.h"
#include "core/demo/demo_step_over.h"
#include "core/motion/kinematics.h"

using namespace manimo;
namespace dj = demo_joint;

namespace {
// The lowest point of a foot's sole, taken as the lower of the toe tip and the point under
// the ankle (the heel region).
double sole_height_cm(const WorldPose& p, int foot) {
  return std::min(p.end_sites[foot].y(), p.positions[foot].y() - DemoBody::ankle_height_cm);
}

struct FootStats {
  double peak_sole_cm = -1e9;         // highest lowest-point of the sole
  double min_over_obstacle_cm = 1e9;  // lowest sole point while any of the foot is over the bar
  int frames_over_obstacle = 0;
  double max_ground_slide_cm = 0;  // while the foot is down
};

FootStats foot_stats(const Motion& m, int foot) {
  FootStats st;
  bool was_down = false;
  Eigen::Vector3d down_at = Eigen::Vector3d::Zero();
  for (int f = 0; f < m.frame_count; ++f) {
    const WorldPose p = forward_kinematics(m, f);
    const double sole = sole_height_cm(p, foot);
    st.peak_sole_cm = std::max(st.peak_sole_cm, sole);
    // The foot spans from 5 cm behind the ankle (heel) to the toe tip.
    const double back_z = p.positions[foot].z() - 5, front_z = p.end_sites[foot].z();
    if (front_z >= StepOverObstacle::near_z_cm && back_z <= StepOverObstacle::far_z_cm) {
      st.min_over_obstacle_cm = std::min(st.min_over_obstacle_cm, sole);
      ++st.frames_over_obstacle;
    }
    const bool down = sole < 0.01;
    if (down && !was_down) down_at = p.positions[foot];
    if (down)
      st.max_ground_slide_cm =
          std::max(st.max_ground_slide_cm, (p.positions[foot] - down_at).norm());
    was_down = down;
  }
  return st;
}
}  // namespace

TEST_CASE("step-over: 9 clips, both feet clear the obstacle, peaks follow the clearance levels") {
  const auto set = demo_step_over_set();
  REQUIRE(set.size() == 9);
  double peak[2][3] = {{0, 0, 0}, {0, 0, 0}};  // [foot][level]
  const auto level_index = [](const std::string& l) {
    return l == "low" ? 0 : l == "medium" ? 1 : 2;
  };
  for (const StepOverParams& p : set) {
    const Motion m = make_step_over_motion(p);
    CHECK(m.frame_count == 120);
    CHECK(m.fps() == doctest::Approx(60));
    const FootStats left = foot_stats(m, dj::left_foot), right = foot_stats(m, dj::right_foot);
    const double h = StepOverObstacle::height_cm;
    for (const auto& [st, clearance, side_name] :
         {std::make_tuple(left, p.left_clearance_cm, "left"),
          std::make_tuple(right, p.right_clearance_cm, "right")}) {
      const char* side = side_name;  // doctest's INFO lambda captures it
      INFO(p.name << " " << side);
      CHECK(st.frames_over_obstacle > 3);
      CHECK(st.min_over_obstacle_cm > h);
      CHECK(st.peak_sole_cm == doctest::Approx(h + clearance).epsilon(0.01));
      CHECK(st.max_ground_slide_cm < 1.0);
    }
    peak[0][level_index(p.left_level)] = left.peak_sole_cm;
    peak[1][level_index(p.right_level)] = right.peak_sole_cm;
    // The feet start side by side at z = 0 and end side by side beyond the obstacle.
    const WorldPose first = forward_kinematics(m, 0),
                    last = forward_kinematics(m, m.frame_count - 1);
    CHECK(std::abs(first.positions[dj::left_foot].z()) < 1e-9);
    CHECK(last.positions[dj::left_foot].z() > StepOverObstacle::far_z_cm + 20);
    CHECK(last.positions[dj::right_foot].z() > StepOverObstacle::far_z_cm + 20);
    // The left foot leads: it is over the obstacle before the right foot leaves the ground.
    std::printf(
        "%-32s peak sole above ground: left %.2f cm, right %.2f cm (obstacle %.0f cm); "
        "min over obstacle %.2f / %.2f cm\n",
        p.name.c_str(), left.peak_sole_cm, right.peak_sole_cm, h, left.min_over_obstacle_cm,
        right.min_over_obstacle_cm);
  }
  for (int foot = 0; foot < 2; ++foot) {
    CHECK(peak[foot][0] < peak[foot][1]);
    CHECK(peak[foot][1] < peak[foot][2]);
  }
}

TEST_CASE("step-over: the left foot leads") {
  const Motion m = make_step_over_motion(demo_step_over_set()[4]);
  int left_first = -1, right_first = -1;
  for (int f = 0; f < m.frame_count; ++f) {
    const WorldPose p = forward_kinematics(m, f);
    if (left_first < 0 && p.positions[dj::left_foot].z() > StepOverObstacle::far_z_cm)
      left_first = f;
    if (right_first < 0 && p.positions[dj::right_foot].z() > StepOverObstacle::far_z_cm)
      right_first = f;
  }
  REQUIRE(left_first > 0);
  REQUIRE(right_first > 0);
  CHECK(left_first < right_first);
}
