#include <doctest/doctest.h>

#include <cmath>
#include <cstdio>

#include "core/demo/demo_grab.h"
#include "core/demo/demo_skeleton.h"
#include "core/motion/kinematics.h"
#include "core/motion/two_bone_ik.h"

using namespace manimo;
namespace dj = demo_joint;

TEST_CASE("two-bone IK reaches reachable targets with the right bone lengths and bend side") {
  const Eigen::Vector3d root(1, 2, 3);
  for (const Eigen::Vector3d& target :
       {Eigen::Vector3d(30, -20, 10), Eigen::Vector3d(1, -50, 3), Eigen::Vector3d(-10, 5, 25)}) {
    const TwoBoneIkSolution s =
        solve_two_bone_ik(root, 30, 26, target, Eigen::Vector3d(0, 0, 1), +1);
    CHECK(s.reached);
    CHECK((s.end - target).norm() < 1e-9);
    CHECK((s.mid - root).norm() == doctest::Approx(30));
    CHECK((s.end - s.mid).norm() == doctest::Approx(26));
    // The middle joint lies on the pole's side of the root -> target line.
    const Eigen::Vector3d dir = (target - root).normalized();
    const Eigen::Vector3d off = (s.mid - root) - (s.mid - root).dot(dir) * dir;
    CHECK(off.dot(Eigen::Vector3d(0, 0, 1) - dir.z() * dir) > 0);
    // The frames put each bone along local -Y and share the hinge (local X).
    CHECK(((s.upper_world * Eigen::Vector3d(0, -30, 0)) - (s.mid - root)).norm() < 1e-9);
    CHECK(((s.lower_world * Eigen::Vector3d(0, -26, 0)) - (s.end - s.mid)).norm() < 1e-9);
    CHECK(((s.upper_world * Eigen::Vector3d::UnitX()) - (s.lower_world * Eigen::Vector3d::UnitX()))
              .norm() < 1e-9);
  }
  // Out of reach: stretched straight toward the target.
  const TwoBoneIkSolution far = solve_two_bone_ik(root, 30, 26, root + Eigen::Vector3d(0, 0, 100),
                                                  Eigen::Vector3d(0, 1, 0), +1);
  CHECK_FALSE(far.reached);
  CHECK((far.end - (root + Eigen::Vector3d(0, 0, 56))).norm() < 1e-6);
  // A straight-down leg with a forward pole has the rest (identity) frames.
  const TwoBoneIkSolution rest = solve_two_bone_ik(
      Eigen::Vector3d::Zero(), 43, 41, Eigen::Vector3d(0, -84, 0), Eigen::Vector3d::UnitZ(), +1);
  CHECK(std::abs(rest.upper_world.w()) == doctest::Approx(1));
  CHECK(std::abs(rest.lower_world.w()) == doctest::Approx(1));
}

TEST_CASE("demo skeleton: the paper's 17 joints, 6 root channels, 3 per joint") {
  const Skeleton s = demo_skeleton();
  CHECK(s.joint_count() == 17);
  CHECK(s.joint_count() == dj::count);
  CHECK(s.channel_count() == 6 + 16 * 3);
  CHECK(s.joints[0].channels.size() == 6);
  const char* names[] = {"Hips",         "Spine",       "Chest",    "Neck",          "Head",
                         "LeftUpperArm", "LeftForearm", "LeftHand", "RightUpperArm", "RightForearm",
                         "RightHand",    "LeftThigh",   "LeftShin", "LeftFoot",      "RightThigh",
                         "RightShin",    "RightFoot"};
  for (int j = 0; j < 17; ++j) CHECK(s.joints[j].name == names[j]);
  // Rest pose: the toes touch the ground, the head top is at adult height.
  const WorldPose p = forward_kinematics(make_rest_motion(s, 1, 1.0 / 60), 0);
  CHECK(p.end_sites[dj::left_foot].y() == doctest::Approx(0));
  CHECK(p.end_sites[dj::head].y() == doctest::Approx(175));
  CHECK(p.positions[dj::left_hand].x() > 0);  // the character's left is +X
  CHECK(p.end_sites[dj::right_foot].z() > p.positions[dj::right_foot].z());  // toes point +Z
}

TEST_CASE("grab: the right wrist ends within 1 cm of each of the 9 targets") {
  double worst_cm = 0;
  for (const GrabTarget& t : demo_grab_targets()) {
    const Motion m = make_grab_motion(t.target_cm);
    REQUIRE(m.frame_count == 90);
    CHECK(m.fps() == doctest::Approx(60));
    const WorldPose first = forward_kinematics(m, 0);
    const WorldPose last = forward_kinematics(m, m.frame_count - 1);
    const double err = (last.positions[dj::right_hand] - t.target_cm).norm();
    worst_cm = std::max(worst_cm, err);
    CHECK_MESSAGE(err < 1.0, t.name);
    // The root stays in place; the feet stay planted; the clip starts in the rest pose.
    double root_moved = 0, foot_moved = 0;
    for (int f = 0; f < m.frame_count; ++f) {
      root_moved =
          std::max(root_moved, (m.translation(f, dj::hips) - m.translation(0, dj::hips)).norm());
      const WorldPose p = forward_kinematics(m, f);
      for (int foot : {dj::left_foot, dj::right_foot})
        foot_moved = std::max(foot_moved, (p.positions[foot] - first.positions[foot]).norm());
    }
    CHECK(root_moved == 0.0);
    CHECK(foot_moved < 1e-6);
    // The start pose is the rest pose with slightly soft knees: arms hang straight down.
    const WorldPose rest = forward_kinematics(make_rest_motion(demo_skeleton(), 1, 1.0 / 60), 0);
    const Eigen::Vector3d arm =
        first.positions[dj::right_hand] - first.positions[dj::right_upper_arm];
    CHECK((arm - (rest.positions[dj::right_hand] - rest.positions[dj::right_upper_arm])).norm() <
          1e-6);
    // Smooth: the wrist's speed starts and ends near zero (ease-in/out).
    const auto wrist = [&](int f) { return forward_kinematics(m, f).positions[dj::right_hand]; };
    CHECK((wrist(1) - wrist(0)).norm() < 0.05);
    CHECK((wrist(72) - wrist(71)).norm() < 0.05);
    const GrabLean lean = grab_lean_for(t.target_cm);
    std::printf("%-20s lean %5.1f deg twist %5.1f deg  wrist error %.2e cm\n", t.name.c_str(),
                lean.lean_deg, lean.twist_deg, err);
  }
  std::printf("grab: max wrist error over 9 targets %.3e cm\n", worst_cm);
}

TEST_CASE("grab: lower and farther targets lean more") {
  const auto targets = demo_grab_targets();
  // Same column, going down the rows; same row, going outward.
  CHECK(grab_lean_for(targets[6].target_cm).lean_deg >
        grab_lean_for(targets[0].target_cm).lean_deg);
  CHECK(grab_lean_for(targets[3].target_cm).lean_deg >=
        grab_lean_for(targets[4].target_cm).lean_deg);
}
