#include <doctest/doctest.h>

#include <cmath>

#include "core/motion/pose_distance.h"
#include "core/prep/time_warp.h"
#include "synthetic_gait.h"

using namespace manimo;
using namespace manimo::test;

namespace {
PoseTrack track_of(const Motion& m) {
  const auto w = pose_joint_weights(m.skeleton(), 1);
  return make_pose_track(m, w, hemisphere_references(m, 0), 0, m.frame_count);
}
Eigen::MatrixXd distances(const PoseTrack& a, const PoseTrack& b) {
  return pose_distance_matrix_sq(a, b).cwiseSqrt();
}
}  // namespace

TEST_CASE("pose weights: 1 / depth below the body root, 0 for the root and above") {
  const Skeleton s = gait_skeleton();
  const auto w = pose_joint_weights(s, s.find("Hips"));
  CHECK(w[s.find("joint_Root")] == 0);
  CHECK(w[s.find("Hips")] == 0);
  CHECK(w[s.find("Spine")] == 1.0);
  CHECK(w[s.find("UpperLeg_L")] == 1.0);
  CHECK(w[s.find("LowerLeg_L")] == 0.5);
  CHECK(w[s.find("Toes_R")] == doctest::Approx(0.25));
  CHECK(w[s.find("LowerArm_L")] == doctest::Approx(1.0 / 3));
}

TEST_CASE(
    "pose distance: q and -q are the same; matrix matches pairwise values; small-angle scale") {
  Motion m = make_gait({});
  Motion flipped = m;
  for (auto& q : flipped.rotations) q.coeffs() = -q.coeffs();
  const auto w = pose_joint_weights(m.skeleton(), 1);
  const auto refs = hemisphere_references(m, 0);
  const PoseTrack a = make_pose_track(m, w, refs, 0, m.frame_count);
  const PoseTrack b = make_pose_track(flipped, w, refs, 0, m.frame_count);
  CHECK((a.frames - b.frames).norm() < 1e-12);
  const Eigen::MatrixXd d = pose_distance_matrix_sq(a, a);
  CHECK(d(10, 50) == doctest::Approx(pose_distance_sq(a, 10, a, 50)));
  CHECK(d(7, 7) < 1e-12);
  // One joint of weight 1 turned by a small angle theta: d^2 = 4 sin^2(theta/4) ~ theta^2 / 4.
  Motion one = make_rest_motion(m.skeleton(), 2, 1.0 / 30);
  one.rotation(1, one.skeleton().find("Spine")) =
      Eigen::Quaterniond(Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitX()));
  const PoseTrack t = make_pose_track(one, w, hemisphere_references(one, 0), 0, 2);
  CHECK(pose_distance_sq(t, 0, t, 1) == doctest::Approx(4 * std::pow(std::sin(0.1 / 4), 2)));
}

TEST_CASE("DTW of a clip with itself is the diagonal at zero cost") {
  const PoseTrack t = track_of(make_gait({}));
  const WarpPath p = dtw_align(distances(t, t));
  CHECK(p.slope_limited);
  CHECK(p.cost <
        1e-4);  // not exactly 0: the distance matrix uses the Gram trick (rounding ~1e-8 per cell)
  REQUIRE(p.pairs.size() == static_cast<size_t>(t.frame_count()));
  for (size_t k = 0; k < p.pairs.size(); ++k) CHECK(p.pairs[k] == std::make_pair(int(k), int(k)));
}

TEST_CASE("DTW recovers a known nonlinear time warp to within a frame") {
  GaitParams gp;
  gp.ramp_frames = 0;
  gp.frames = 100;
  const Motion reference = make_gait(gp);
  // The clip shows the reference at times tau(k), k = 0..79: slower at first, then faster.
  const int m = 80;
  std::vector<double> tau(m);
  for (int k = 0; k < m; ++k) {
    const double u = double(k) / (m - 1);
    tau[k] = 99.0 * (u + 0.12 * std::sin(kPi * u) * (1 - u));
  }
  const Motion clip = resample_motion(reference, tau, 1.0 / 30);
  const WarpPath p = dtw_align(distances(track_of(reference), track_of(clip)));
  CHECK(p.slope_limited);
  CHECK(p.pairs.front() == std::make_pair(0, 0));
  CHECK(p.pairs.back() == std::make_pair(99, m - 1));
  // Monotonic, unit steps; with P = 1 no two moves in a row along the same axis alone.
  for (size_t k = 1; k < p.pairs.size(); ++k) {
    const int di = p.pairs[k].first - p.pairs[k - 1].first,
              dj = p.pairs[k].second - p.pairs[k - 1].second;
    CHECK(di >= 0);
    CHECK(dj >= 0);
    CHECK(di + dj >= 1);
    CHECK(di <= 1);
    CHECK(dj <= 1);
    if (k >= 2) {
      const int pdi = p.pairs[k - 1].first - p.pairs[k - 2].first,
                pdj = p.pairs[k - 1].second - p.pairs[k - 2].second;
      CHECK_FALSE((di == 0 && pdi == 0));
      CHECK_FALSE((dj == 0 && pdj == 0));
    }
  }
  // warp(i) = clip frame showing reference frame i = tau^-1(i).
  const std::vector<double> warp = warp_from_path(p, 100);
  double worst = 0;
  for (int i = 0; i < 100; ++i) {
    int k = 0;
    while (k + 1 < m && tau[k + 1] < i) ++k;
    const double inv = k + 1 < m ? k + (i - tau[k]) / (tau[k + 1] - tau[k]) : m - 1;
    worst = std::max(worst, std::abs(warp[i] - std::clamp(inv, 0.0, double(m - 1))));
  }
  MESSAGE("worst warp error " << worst << " frames");
  CHECK(worst < 1.0);
}

TEST_CASE("DTW falls back to plain steps when lengths differ by more than a factor 2") {
  GaitParams gp;
  gp.ramp_frames = 0;
  const Motion a = make_gait(gp);
  std::vector<double> tau;
  for (int k = 0; k < 50; ++k) tau.push_back(k * 239.0 / 49);
  const Motion b = resample_motion(a, tau, 1.0 / 30);
  const WarpPath p = dtw_align(distances(track_of(a), track_of(b)));
  CHECK_FALSE(p.slope_limited);
  CHECK(p.pairs.front() == std::make_pair(0, 0));
  CHECK(p.pairs.back() == std::make_pair(239, 49));
  const std::vector<double> warp = warp_from_path(p, 240);
  for (int i = 1; i < 240; ++i) CHECK(warp[i] >= warp[i - 1]);
}

TEST_CASE("resampling: integer frames are copied, half frames are slerp and lerp midpoints") {
  const Motion m = make_gait({});
  const Motion r = resample_motion(m, {0.0, 10.0, 10.5, 239.0}, 0.05);
  CHECK(r.frame_count == 4);
  CHECK(r.frame_time_s == 0.05);
  const int leg = m.skeleton().find("UpperLeg_L");
  CHECK(r.rotation(1, leg).angularDistance(m.rotation(10, leg)) < 1e-12);
  CHECK(r.rotation(3, leg).angularDistance(m.rotation(239, leg)) < 1e-12);
  const double whole = m.rotation(10, leg).angularDistance(m.rotation(11, leg));
  CHECK(r.rotation(2, leg).angularDistance(m.rotation(10, leg)) == doctest::Approx(whole / 2));
  CHECK(r.rotation(2, leg).angularDistance(m.rotation(11, leg)) == doctest::Approx(whole / 2));
  CHECK((r.translation(2, 1) - 0.5 * (m.translation(10, 1) + m.translation(11, 1))).norm() < 1e-12);
  for (const auto& q : r.rotations) CHECK(std::abs(q.norm() - 1) < 1e-12);
}

TEST_CASE("make_hemisphere_consistent flips signs only") {
  Motion m = make_gait({});
  const Motion original = m;
  for (int f = 0; f < m.frame_count; f += 3)
    for (int j = 0; j < m.joint_count(); ++j)
      m.rotation(f, j).coeffs() = -m.rotation(f, j).coeffs();
  make_hemisphere_consistent(m, hemisphere_references(original, 0));
  for (size_t i = 0; i < m.rotations.size(); ++i)
    CHECK((m.rotations[i].coeffs() - original.rotations[i].coeffs()).norm() < 1e-15);
}

TEST_CASE("pose_distance_matrix: the square root of the squared matrix, equal poses exactly 0") {
  const PoseTrack t = track_of(make_gait({}));
  const Eigen::MatrixXd d = pose_distance_matrix(t, t);
  CHECK(d.diagonal().cwiseAbs().maxCoeff() == 0.0);
  CHECK((d - distances(t, t)).cwiseAbs().maxCoeff() < 1e-6);
  CHECK(dtw_align(d).cost == 0.0);
  for (int i = 0; i < t.frame_count(); i += 7)
    for (int j = 0; j < t.frame_count(); j += 5)
      CHECK(d(i, j) == doctest::Approx(std::sqrt(pose_distance_sq(t, i, t, j))).epsilon(1e-12));
}

TEST_CASE("DTW through held poses keeps the diagonal despite rounding-sized differences") {
  // A matrix that is 0 on a block of held frames except for noise far below any pose change:
  // every path through the block costs the same, so the diagonal is kept.
  const int n = 20;
  Eigen::MatrixXd d(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) d(i, j) = std::abs(i - j) * 0.1;
  for (int i = 5; i < 15; ++i)
    for (int j = 5; j < 15; ++j) d(i, j) = 1e-15 * ((i * 7 + j * 3) % 5);
  const WarpPath path = dtw_align(d);
  REQUIRE(path.pairs.size() == static_cast<size_t>(n));
  for (int k = 0; k < n; ++k) CHECK(path.pairs[k] == std::make_pair(k, k));
}
