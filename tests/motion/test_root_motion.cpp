#include <doctest/doctest.h>

#include <cmath>

#include "core/motion/kinematics.h"
#include "core/motion/root_motion.h"
#include "core/prep/common_frame.h"
#include "synthetic_gait.h"

using namespace manimo;
using namespace manimo::test;

namespace {
const Eigen::Vector3d kForward = hips_base().conjugate() * Eigen::Vector3d::UnitZ();

double max_joint_error(const Motion& a, const Motion& b) {
  const auto pa = joint_positions_all_frames(a), pb = joint_positions_all_frames(b);
  double worst = 0;
  for (size_t i = 0; i < pa.size(); ++i) worst = std::max(worst, (pa[i] - pb[i]).norm());
  return worst;
}
}  // namespace

TEST_CASE("root motion round trip: deltas integrate back to the original root track") {
  GaitParams p;
  p.heading_rad = 2.5;
  p.start_xz = {-300, 420};
  p.turn_per_frame_rad = 0.02;  // a curving walk: heading changes by ~270 degrees in all
  const Motion original = make_gait(p);
  const int hips = original.skeleton().find("Hips");
  const RootMotion root = root_motion_of(original, hips, kForward);
  REQUIRE(root.frame_count() == original.frame_count);
  CHECK(root.start_xz.x() == doctest::Approx(-300));
  CHECK(root.start_xz.y() == doctest::Approx(420));
  CHECK(root.step_xz[0].norm() == 0);
  CHECK(root.turn_rad[0] == 0);

  Motion rebuilt = original;
  for (int f = 0; f < rebuilt.frame_count; ++f) {  // wipe the root track first
    rebuilt.rotation(f, hips) = Eigen::Quaterniond::Identity();
    rebuilt.translation(f, hips).setZero();
  }
  integrate_root_motion(root, hips, rebuilt);
  double worst_t = 0, worst_angle = 0;
  for (int f = 0; f < original.frame_count; ++f) {
    worst_t =
        std::max(worst_t, (rebuilt.translation(f, hips) - original.translation(f, hips)).norm());
    worst_angle = std::max(worst_angle,
                           rebuilt.rotation(f, hips).angularDistance(original.rotation(f, hips)));
  }
  CHECK(worst_t < 1e-9);
  CHECK(worst_angle < 1e-9);
  CHECK(max_joint_error(original, rebuilt) < 1e-9);
  // Sign-continuous output quaternions.
  for (int f = 1; f < rebuilt.frame_count; ++f)
    CHECK(rebuilt.rotation(f, hips).dot(rebuilt.rotation(f - 1, hips)) > 0);
}

TEST_CASE("root motion is the same for a walk in any world direction") {
  GaitParams a, b;
  a.heading_rad = 0;
  b.heading_rad = kPi;  // the Bandai -Z takes
  b.start_xz = {120, -543};
  const RootMotion ra = root_motion_of(make_gait(a), 1, kForward);
  const RootMotion rb = root_motion_of(make_gait(b), 1, kForward);
  double worst = 0;
  for (int f = 0; f < ra.frame_count(); ++f) {
    worst = std::max(worst, (ra.step_xz[f] - rb.step_xz[f]).norm());
    worst = std::max(worst, std::abs(ra.turn_rad[f] - rb.turn_rad[f]));
    worst = std::max(worst, std::abs(ra.height[f] - rb.height[f]));
    worst = std::max(worst, ra.tilt[f].angularDistance(rb.tilt[f]));
  }
  CHECK(worst < 1e-9);
  // Steps point forward (+z in the heading frame) at the walking speed.
  CHECK(ra.step_xz[120].y() == doctest::Approx(4.0).epsilon(0.1));
  CHECK(std::abs(ra.step_xz[120].x()) < 0.5);
  CHECK(ra.start_heading_rad == doctest::Approx(0.0));  // the pelvis sway is 0 at the first frame
  CHECK(std::abs(std::remainder(rb.start_heading_rad - kPi, 2 * kPi)) < 1e-9);
}

TEST_CASE("blending the root motions of opposite walks, then integrating, walks forward") {
  // After the common frame both clips face +Z; the average of their root motions is a walk
  // along +Z, not a moonwalk (which averaging world positions of +Z and -Z walks would give).
  GaitParams a, b;
  b.heading_rad = kPi;
  b.speed_per_frame = 3.0;
  const RootMotion ra = root_motion_of(make_gait(a), 1, kForward);
  const RootMotion rb = root_motion_of(make_gait(b), 1, kForward);
  RootMotion mix = ra;
  for (int f = 0; f < mix.frame_count(); ++f) {
    mix.step_xz[f] = 0.5 * (ra.step_xz[f] + rb.step_xz[f]);
    mix.turn_rad[f] = 0.5 * (ra.turn_rad[f] + rb.turn_rad[f]);
    mix.height[f] = 0.5 * (ra.height[f] + rb.height[f]);
    mix.tilt[f] = ra.tilt[f].slerp(0.5, rb.tilt[f]);
  }
  Motion out = make_gait(a);
  integrate_root_motion(mix, 1, out);
  const Eigen::Vector3d end = out.translation(out.frame_count - 1, 1);
  // Clip a travels 4 cm/frame at full pace, clip b 3: the mix about 3.5 cm/frame along +Z.
  const Eigen::Vector3d end_a = make_gait(a).translation(a.frames - 1, 1);
  CHECK(end.z() == doctest::Approx(end_a.z() * 3.5 / 4.0).epsilon(0.02));
  CHECK(std::abs(end.x()) < 1.0);
}

TEST_CASE("common frame: start at the origin facing +Z, joints below follow rigidly") {
  GaitParams p;
  p.heading_rad = -2.0;
  p.start_xz = {250, -80};
  p.ramp_frames = 0;
  const Motion original = make_gait(p);
  Motion m = original;
  std::vector<const Motion*> ms = {&original};
  const BodyLayout body = analyse_body(ms);
  to_common_frame(m, body, true);
  const Eigen::Vector3d p0 = m.translation(0, body.body_root);
  CHECK(std::abs(p0.x()) < 1e-9);
  CHECK(std::abs(p0.z()) < 1e-9);
  CHECK(p0.y() == doctest::Approx(original.translation(0, body.body_root).y()));
  CHECK(std::abs(clip_facing_rad(m, body, true)) < 1e-9);
  const Eigen::Vector3d p_end = m.translation(m.frame_count - 1, body.body_root);
  CHECK(p_end.z() > 800);
  CHECK(std::abs(p_end.x()) < 0.02 * p_end.z());
  // Every joint from the body root down is moved by one rigid motion: pairwise distances
  // inside a frame are kept (the static joint_Root stays where it is).
  const WorldPose a = forward_kinematics(original, 77), b = forward_kinematics(m, 77);
  CHECK(b.positions[0] == a.positions[0]);
  for (size_t i = 1; i < a.positions.size(); ++i)
    for (size_t j = 1; j < a.positions.size(); ++j)
      CHECK((a.positions[i] - a.positions[j]).norm() ==
            doctest::Approx((b.positions[i] - b.positions[j]).norm()));
  // Non-root joints' local rotations are untouched.
  for (int f = 0; f < m.frame_count; ++f)
    for (int j = body.body_root + 1; j < m.joint_count(); ++j)
      CHECK(m.rotation(f, j).coeffs() == original.rotation(f, j).coeffs());
}

TEST_CASE("common frame handles a non-identity static parent above the body root") {
  GaitParams p;
  p.heading_rad = 0.9;
  p.start_xz = {40, 60};
  Motion m = make_gait(p);
  // Give joint_Root a constant rotation and offset; Hips local values are made to keep the
  // same world motion.
  const Eigen::Quaterniond pr(Eigen::AngleAxisd(0.7, Eigen::Vector3d(0.2, 1, 0.1).normalized()));
  const Eigen::Vector3d pt(5, 3, -7);
  for (int f = 0; f < m.frame_count; ++f) {
    m.rotation(f, 0) = pr;
    m.translation(f, 0) = pt;
    m.rotation(f, 1) = pr.conjugate() * m.rotation(f, 1);
    m.translation(f, 1) = pr.conjugate() * (m.translation(f, 1) - pt);
  }
  std::vector<const Motion*> ms = {&m};
  const BodyLayout body = analyse_body(ms);
  CHECK(body.body_root == 1);
  Motion moved = m;
  to_common_frame(moved, body, true);
  const RigidTransform parent = parent_world_transform(moved, 1);
  const RigidTransform w0 = body_root_world(moved, 1, parent, 0);
  CHECK(std::abs(w0.translation.x()) < 1e-9);
  CHECK(std::abs(w0.translation.z()) < 1e-9);
  CHECK(std::abs(clip_facing_rad(moved, body, true)) < 1e-9);
  // The root motion round trip also holds under the static parent.
  const RootMotion r = root_motion_of(moved, 1, body.forward_local);
  Motion back = moved;
  integrate_root_motion(r, 1, back);
  CHECK(max_joint_error(moved, back) < 1e-9);
}

namespace {
// A static root above a moving Hips, a chain up to a wrist with an End Site, and a bare
// elbow: every joint's offset is known, so world positions follow by hand.
Skeleton track_skeleton() {
  Skeleton s;
  using C = Channel;
  s.joints.push_back({"joint_Root", -1, {0, 0, 0}, {}, false, "", {}});
  s.joints.push_back(
      {"Hips",
       0,
       {0, 90, 0},
       {C::Xposition, C::Yposition, C::Zposition, C::Zrotation, C::Xrotation, C::Yrotation},
       false,
       "",
       {}});
  s.joints.push_back({"RightElbow", 1, {15, 40, 0}, {C::Zrotation}, false, "", {}});
  s.joints.push_back({"RightWrist", 2, {0, -40, 5}, {C::Zrotation}, true, "", {0, -10, 0}});
  return s;
}
}  // namespace

TEST_CASE("cycle displacement: one cycle's horizontal travel of a walk, last step included") {
  // Constant speed: 3 cm a frame along heading 0.7 rad for 40 frames is one 120 cm cycle,
  // whatever the joints and the bobbing height do.
  const int frames = 40;
  Motion walk = make_rest_motion(track_skeleton(), frames, 1.0 / 30);
  const Eigen::Vector3d forward(std::sin(0.7), 0, std::cos(0.7));
  for (int f = 0; f < frames; ++f) {
    walk.translation(f, 1) = Eigen::Vector3d(0, 90 + 2 * std::sin(0.3 * f), 0) + 3.0 * f * forward;
    walk.rotation(f, 1) = Eigen::AngleAxisd(0.2 * std::sin(0.5 * f), Eigen::Vector3d::UnitY());
    walk.rotation(f, 2) = Eigen::AngleAxisd(0.4 * std::cos(0.5 * f), Eigen::Vector3d::UnitZ());
  }
  const Eigen::Vector3d d = cycle_displacement(walk, 1);
  CHECK(d.x() == doctest::Approx(120 * std::sin(0.7)).epsilon(1e-12));
  CHECK(d.y() == 0);
  CHECK(d.z() == doctest::Approx(120 * std::cos(0.7)).epsilon(1e-12));

  // Accelerating: x = 0.5 f^2 over frames 0..9 travels 40.5 cm, and the step after the last
  // frame is taken as the last one (40.5 - 32 = 8.5 cm): 49 cm. z = -2 f: 20 cm backwards.
  Motion speeding = make_rest_motion(track_skeleton(), 10, 1.0 / 30);
  for (int f = 0; f < 10; ++f)
    speeding.translation(f, 1) = Eigen::Vector3d(0.5 * f * f, 90 + f, -2.0 * f);
  const Eigen::Vector3d s = cycle_displacement(speeding, 1);
  CHECK(s.x() == doctest::Approx(49));
  CHECK(s.y() == 0);
  CHECK(s.z() == doctest::Approx(-20));
  // The static root joint above does not travel.
  CHECK(cycle_displacement(speeding, 0).norm() == 0);
  // Degenerate inputs give no displacement rather than reading out of range.
  CHECK(cycle_displacement(make_rest_motion(track_skeleton(), 1, 1.0 / 30), 1).norm() == 0);
  CHECK(cycle_displacement(speeding, 4).norm() == 0);
  CHECK(cycle_displacement(speeding, -1).norm() == 0);
}

TEST_CASE("root and wrist tracks: the root on the ground, the wrist at its End Site") {
  // Hips at (f, 90 + f, 2 f), turned 90 degrees about +Y (local x -> world -z, local z ->
  // world x): the wrist's End Site is at Hips + R (15, -10, 5) = Hips + (5, -10, -15), the
  // elbow (no End Site) at Hips + R (15, 40, 0) = Hips + (0, 40, -15).
  const int frames = 6;
  Motion m = make_rest_motion(track_skeleton(), frames, 1.0 / 30);
  for (int f = 0; f < frames; ++f) {
    m.translation(f, 1) = Eigen::Vector3d(f, 90 + f, 2.0 * f);
    m.rotation(f, 1) = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY());
  }
  const RootWristTracks t = root_wrist_tracks(m, 1, 3);
  REQUIRE(t.root_ground.size() == static_cast<size_t>(frames));
  REQUIRE(t.wrist.size() == static_cast<size_t>(frames));
  for (int f = 0; f < frames; ++f) {
    CAPTURE(f);
    CHECK(t.root_ground[f].x() == doctest::Approx(f));
    CHECK(t.root_ground[f].y() == 0);
    CHECK(t.root_ground[f].z() == doctest::Approx(2.0 * f));
    CHECK((t.wrist[f] - Eigen::Vector3d(f + 5, 80 + f, 2.0 * f - 15)).norm() < 1e-9);
  }
  const RootWristTracks elbow = root_wrist_tracks(m, 1, 2);
  REQUIRE(elbow.wrist.size() == static_cast<size_t>(frames));
  CHECK((elbow.wrist[2] - Eigen::Vector3d(2, 132, -11)).norm() < 1e-9);
  // No wrist: only the root's track. A root out of range: nothing.
  const RootWristTracks root_only = root_wrist_tracks(m, 1, -1);
  CHECK(root_only.root_ground.size() == static_cast<size_t>(frames));
  CHECK(root_only.wrist.empty());
  CHECK(root_wrist_tracks(m, 7, 3).root_ground.empty());
  CHECK(root_wrist_tracks(m, 7, 3).wrist.empty());
}
