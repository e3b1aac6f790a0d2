// Features and feature distances against hand-computed expectations: the weight formula,
// distances equal to the documented weighted RMS of joint angles, sign and 180-degree
// robustness, and the Bandai skeleton's weights.
#include <doctest/doctest.h>

#include <cmath>

#include "core/bvh/bvh.h"
#include "core/embed/features.h"
#include "synthetic_gait.h"
#include "test_support.h"

using namespace manimo;

namespace {
Eigen::Quaterniond about(double angle, const Eigen::Vector3d& axis) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(angle, axis.normalized()));
}
}  // namespace

TEST_CASE("joint weights: 1 / depth below the body root; 0 at and above it") {
  const Skeleton s = test::gait_skeleton();  // joint_Root > Hips > {Spine > {Head, arms}, legs}
  const int hips = s.find("Hips");
  const std::vector<double> w = joint_weights(s, hips);
  CHECK(w[s.find("joint_Root")] == 0.0);
  CHECK(w[hips] == 0.0);
  CHECK(w[s.find("Spine")] == 1.0);
  CHECK(w[s.find("UpperLeg_L")] == 1.0);
  CHECK(w[s.find("Head")] == 0.5);
  CHECK(w[s.find("UpperArm_R")] == 0.5);
  CHECK(w[s.find("LowerLeg_R")] == 0.5);
  CHECK(w[s.find("LowerArm_L")] == doctest::Approx(1.0 / 3));
  CHECK(w[s.find("Foot_L")] == doctest::Approx(1.0 / 3));
  CHECK(w[s.find("Toes_R")] == 0.25);
  // A body root without children: every weight is 0.
  CHECK(joint_weights(s, s.find("Toes_R")) == std::vector<double>(s.joint_count(), 0.0));
}

TEST_CASE("joint weights of a joint without rotation channels are 0") {
  Skeleton s = test::gait_skeleton();
  s.joints[s.find("Head")].channels = {Channel::Xposition, Channel::Yposition, Channel::Zposition};
  const std::vector<double> w = joint_weights(s, s.find("Hips"));
  CHECK(w[s.find("Head")] == 0.0);
  CHECK(w[s.find("Spine")] == 1.0);
}

TEST_CASE("feature distance is the weighted RMS over frames of the joint angle differences") {
  const Skeleton s = test::gait_skeleton();
  const int frames = 10;
  Motion a = make_rest_motion(s, frames, 1.0 / 30);
  Motion b = a;
  const int leg = s.find("UpperLeg_L"), foot = s.find("Foot_R"), hips = s.find("Hips");
  // Joint differences: UpperLeg_L by 0.2 rad in every frame, Foot_R by 0.3 rad in half the
  // frames, Hips (excluded) by 1 rad.
  for (int f = 0; f < frames; ++f) {
    a.rotation(f, leg) = about(0.1, {1, 0, 0});
    b.rotation(f, leg) = about(0.3, {1, 0, 0});
    if (f % 2 == 0) b.rotation(f, foot) = about(0.3, {0, 1, 1});
    b.rotation(f, hips) = about(1.0, {0, 1, 0});
  }
  const FeatureBasis basis = feature_basis({&a}, joint_weights(s, hips));  // reference from a alone
  CHECK(basis.feature_size(frames) == 3 * 14 * frames);                    // 14 joints below Hips
  const Eigen::VectorXd fa = motion_feature(a, basis), fb = motion_feature(b, basis);
  REQUIRE(fa.size() == basis.feature_size(frames));
  // d^2 = (1/L) sum_f sum_j w_j angle^2 = 1 * 0.2^2 + (1/3) * 0.3^2 / 2 (rotations about one
  // axis from a common reference: log differences are the angle differences exactly).
  const double expected = std::sqrt(0.2 * 0.2 + (1.0 / 3) * 0.3 * 0.3 / 2);
  CHECK((fa - fb).norm() == doctest::Approx(expected).epsilon(1e-12));
  const Eigen::MatrixXd d = pairwise_distances(feature_matrix({&a, &b}, basis));
  CHECK(d(0, 1) == doctest::Approx(expected).epsilon(1e-12));
}

TEST_CASE("features do not depend on the quaternion sign and are continuous through 180 degrees") {
  const Skeleton s = test::gait_skeleton();
  const int leg = s.find("UpperLeg_R");
  Motion a = make_rest_motion(s, 1, 1.0 / 30), b = a, c = a;
  // Bandai's upper legs sit near 180 degrees: 179 and 181 degrees about one axis are 2 degrees
  // apart, while their plain rotation logs point in opposite directions (|difference| ~ 2 pi).
  const double deg = 3.14159265358979323846 / 180;
  a.rotation(0, leg) = about(179 * deg, {0, 0, 1});
  b.rotation(0, leg) = about(181 * deg, {0, 0, 1});
  c.rotation(0, leg) = Eigen::Quaterniond(-b.rotation(0, leg).coeffs());  // same rotation as b
  const FeatureBasis basis = feature_basis({&a, &b}, joint_weights(s, s.find("Hips")));
  const Eigen::MatrixXd d = pairwise_distances(feature_matrix({&a, &b, &c}, basis));
  CHECK(d(0, 1) == doctest::Approx(2 * deg).epsilon(1e-9));  // weight 1, one frame
  CHECK(d(1, 2) == doctest::Approx(0.0));
}

TEST_CASE("the basis reference is the chordal mean rotation, whatever the signs") {
  const Skeleton s = test::gait_skeleton();
  const int spine = s.find("Spine");
  Motion m = make_rest_motion(s, 3, 1.0 / 30);
  m.rotation(0, spine) = about(0.5, {0, 1, 0});
  m.rotation(1, spine) = Eigen::Quaterniond(-about(0.7, {0, 1, 0}).coeffs());
  m.rotation(2, spine) = about(0.6, {0, 1, 0});
  const FeatureBasis basis = feature_basis({&m}, joint_weights(s, s.find("Hips")));
  CHECK(basis.reference[spine].angularDistance(about(0.6, {0, 1, 0})) < 1e-3);
  CHECK(basis.reference[s.find("Head")].angularDistance(Eigen::Quaterniond::Identity()) < 1e-12);
}

TEST_CASE("feature_matrix of a set uses the set's basis; the older form agrees") {
  PreparedSet set;
  set.skeleton = test::gait_skeleton();
  set.body_root = set.skeleton.find("Hips");
  set.frames = 40;
  for (double swing : {0.3, 0.4, 0.5}) {
    test::GaitParams p;
    p.frames = 40;
    p.ramp_frames = 0;
    p.swing_rad = swing;
    set.clips.push_back({"c", "", test::make_gait(p), 0, 40, {}});
  }
  const Eigen::MatrixXd f1 = feature_matrix(set);
  const Eigen::MatrixXd f2 = feature_matrix(set, joint_weights(set.skeleton, set.body_root));
  CHECK(f1.rows() == 3);
  CHECK((f1 - f2).norm() == 0.0);
  const Eigen::MatrixXd d = pairwise_distances(f1);
  CHECK(d(0, 1) > 0);
  CHECK(d(0, 2) > d(0, 1));  // swing 0.3 is nearer 0.4 than 0.5
}

TEST_CASE("Bandai skeleton: weights by depth below Hips; features well away from the log's cut") {
  const std::vector<std::string> files = test::bandai_files("_walk_normal_00");
  if (files.empty()) {
    MESSAGE("SKIPPED: ../shared/data/bandai is absent; this test needs the real data");
    return;
  }
  auto r = read_bvh(files.front());
  REQUIRE(r.ok());
  const Skeleton& s = r->motion.skeleton();
  const std::vector<double> w = joint_weights(s, s.find("Hips"));
  CHECK(w[s.find("joint_Root")] == 0.0);
  CHECK(w[s.find("Hips")] == 0.0);
  CHECK(w[s.find("Spine")] == 1.0);
  CHECK(w[s.find("UpperLeg_L")] == 1.0);
  CHECK(w[s.find("Chest")] == 0.5);
  CHECK(w[s.find("Shoulder_L")] == doctest::Approx(1.0 / 3));
  CHECK(w[s.find("Hand_R")] == doctest::Approx(1.0 / 6));
  CHECK(w[s.find("Toes_L")] == 0.25);
  // Relative to the mean rotation every joint stays far from 180 degrees, where the log
  // would flip (the raw UpperLeg rotations reach 180 degrees in this clip).
  const FeatureBasis basis = feature_basis({&r->motion}, w);
  double max_angle = 0;
  for (int f = 0; f < r->motion.frame_count; ++f)
    for (int j = 0; j < s.joint_count(); ++j)
      if (w[j] > 0)
        max_angle =
            std::max(max_angle, basis.reference[j].angularDistance(r->motion.rotation(f, j)));
  MESSAGE("largest joint angle from the reference rotation: ", max_angle, " rad");
  CHECK(max_angle < 2.0);
}

TEST_CASE("motion_pointers lists every motion in order") {
  test::GaitParams p;
  p.frames = 30;
  std::vector<Motion> motions;
  for (double swing : {0.3, 0.5, 0.6}) {
    p.swing_rad = swing;
    motions.push_back(test::make_gait(p));
  }
  const std::vector<double> w =
      joint_weights(motions[0].skeleton(), motions[0].skeleton().find("Hips"));
  const std::vector<const Motion*> ptrs = motion_pointers(motions);
  CHECK(ptrs == std::vector<const Motion*>{&motions[0], &motions[1], &motions[2]});
  const FeatureBasis basis = feature_basis(ptrs, w);
  const Eigen::MatrixXd f = feature_matrix(ptrs, basis);
  REQUIRE(f.rows() == 3);
  CHECK((f.row(1).transpose() - motion_feature(motions[1], basis)).norm() == 0.0);
}
