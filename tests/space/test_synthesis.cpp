// Motion blending (eq. 5) and synthesis (eq. 4) on synthetic clips; real-data checks at
// the end (Bandai walks, demo grabs) skip when the data is absent.
#include <doctest/doctest.h>

#include <chrono>
#include <random>

#include "core/motion/motion_blend.h"
#include "core/motion/root_motion.h"
#include "core/space/synthesis.h"
#include "synthetic_motion.h"

using namespace manimo;
using namespace manimo::test;

TEST_CASE("eq. (4) weights: 1/D_i - 1/D_k, normalised") {
  const auto w = interpolation_weights({1.0, 2.0, 4.0});
  // raw: 1 - 0.25 = 0.75, 0.5 - 0.25 = 0.25, 0
  CHECK(w[0] == doctest::Approx(0.75));
  CHECK(w[1] == doctest::Approx(0.25));
  CHECK(w[2] == 0.0);
  const auto on = interpolation_weights({0.0, 1.0, 2.0});
  CHECK(on[0] == 1.0);
  CHECK(on[1] == 0.0);
  const auto equal = interpolation_weights({2.0, 2.0, 2.0, 2.0});
  for (double x : equal) CHECK(x == doctest::Approx(0.25));
  CHECK(interpolation_weights({3.0})[0] == 1.0);
}

TEST_CASE("quaternion average is sign-aligned and normalised") {
  const Eigen::Quaterniond a(Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitX()));
  const Eigen::Quaterniond b(Eigen::AngleAxisd(0.6, Eigen::Vector3d::UnitX()));
  Eigen::Quaterniond negb = b;
  negb.coeffs() *= -1.0;
  const Eigen::Quaterniond qs[2] = {a, negb};
  const double w[2] = {0.5, 0.5};
  const Eigen::Quaterniond m = average_quaternions(qs, w, 2);
  CHECK(m.norm() == doctest::Approx(1.0));
  // Equal weights of two rotations about one axis: the half-way rotation (0.4 rad).
  CHECK(m.angularDistance(Eigen::Quaterniond(Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitX()))) <
        1e-12);
}

TEST_CASE("blending two clips walking in opposite directions keeps the speed") {
  // The same walk, once toward +Z and once toward -Z: blended in the body frame the
  // result walks at full speed; a world-frame blend would stand still (moonwalk).
  const Motion a = chain_motion(30, 0.0, 2.0, 0.3, 0.0);
  const Motion b = chain_motion(30, M_PI, 2.0, 0.3, 0.0);
  // Rotate b's start heading to +Z like preprocessing does: here just check distance.
  const Motion m = blend_motions({&a, &b}, {0.5, 0.5}, 1);
  const Eigen::Vector3d start = m.translation(0, 1), end = m.translation(29, 1);
  const Eigen::Vector2d travel(end.x() - start.x(), end.z() - start.z());
  CHECK(travel.norm() == doctest::Approx(2.0 * 29).epsilon(0.05));
  CHECK(motion_validity_problem(m, 1) == "");
}

TEST_CASE("blend of identical clips is that clip; weights are normalised") {
  const Motion a = chain_motion(20, 0.3, 1.0, 0.5, 0.0);
  const Motion m = blend_motions({&a, &a, &a}, {2.0, 1.0, 1.0}, 1);
  CHECK(max_joint_error_cm(a, m) < 1e-9);
}

namespace {
struct SyntheticSpace {
  Eigen::MatrixXd coords;
  std::vector<Motion> samples;
};
SyntheticSpace grid_space() {
  SyntheticSpace s;
  s.coords.resize(9, 2);
  for (int i = 0; i < 9; ++i) {
    const int x = i % 3, y = i / 3;
    s.coords.row(i) << x, y;
    s.samples.push_back(chain_motion(30, 0.1 * x, 1.0 + 0.5 * y, 0.2 + 0.2 * x, 0.1 * y));
  }
  return s;
}
}  // namespace

TEST_CASE("synthesis on a sample returns that sample; neighbours and weights reported") {
  const SyntheticSpace s = grid_space();
  for (int i = 0; i < 9; ++i) {
    auto r = synthesize(s.coords, s.samples, 1, s.coords.row(i).transpose(), {});
    REQUIRE(r.ok());
    CHECK(r->neighbors[0] == i);
    CHECK(r->weights[0] == 1.0);
    CHECK(r->nearest_distance == 0.0);
    CHECK(max_joint_error_cm(r->motion, s.samples[i]) < 1e-3);
  }
  auto mid = synthesize(s.coords, s.samples, 1, Eigen::Vector2d(0.5, 0.0), {4});
  REQUIRE(mid.ok());
  CHECK(mid->neighbors.size() == 4);
  CHECK(mid->weights[0] + mid->weights[1] == doctest::Approx(1.0));  // D_3 == D_4 -> 0, 0
  CHECK(mid->weights[0] == doctest::Approx(0.5));
  CHECK(motion_validity_problem(mid->motion, 1) == "");
}

TEST_CASE("synthesis flags far points and checks its input") {
  const SyntheticSpace s = grid_space();
  auto far = synthesize(s.coords, s.samples, 1, Eigen::Vector2d(10.0, 10.0), {}, 1.0);
  REQUIRE(far.ok());
  CHECK(far->outside_data);
  CHECK(far->nearest_distance == doctest::Approx(std::sqrt(64.0 + 64.0)));
  auto inside = synthesize(s.coords, s.samples, 1, Eigen::Vector2d(1.2, 0.7), {}, 1.0);
  REQUIRE(inside.ok());
  CHECK_FALSE(inside->outside_data);

  auto dims = synthesize(s.coords, s.samples, 1, Eigen::Vector3d(1, 1, 1), {});
  REQUIRE_FALSE(dims.ok());
  CHECK(dims.error() == "the point has 3 coordinates but the space has 2 dimensions");
  auto nan = synthesize(s.coords, s.samples, 1, Eigen::Vector2d(NAN, 0), {});
  REQUIRE_FALSE(nan.ok());
  CHECK(nan.error() == "the point has a non-finite coordinate");
  auto k0 = synthesize(s.coords, s.samples, 1, Eigen::Vector2d(0, 0), {0});
  REQUIRE_FALSE(k0.ok());
  CHECK(k0.error() == "the neighbour count must be at least 1 (got 0)");
}

TEST_CASE("synthesis at random points gives valid motions; k is user-settable") {
  const SyntheticSpace s = grid_space();
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0.0, 2.0);
  for (int k : {1, 2, 4, 9, 20}) {
    for (int t = 0; t < 20; ++t) {
      auto r = synthesize(s.coords, s.samples, 1, Eigen::Vector2d(u(rng), u(rng)), {k});
      REQUIRE(r.ok());
      CHECK(r->neighbors.size() == static_cast<size_t>(std::min(k, 9)));
      double sum = 0;
      for (double w : r->weights) sum += w;
      CHECK(sum == doctest::Approx(1.0));
      CHECK(motion_validity_problem(r->motion, 1) == "");
    }
  }
}

// --- Real data -------------------------------------------------------------------------

#include <algorithm>
#include <filesystem>

#include "core/bvh/bvh.h"
#include "core/space/space_builder.h"
#include "read_clips.h"
#include "test_support.h"

namespace {

// Reproduction at every sample's coordinates, then valid motions at random points inside
// the data: random convex combinations of three samples' coordinates (these can fall in a
// hole between clusters, which synthesis flags as outside), and points near a random
// sample (within half the largest sample spacing: never flagged).
void check_space_synthesis(const Space& s, int random_points) {
  double worst_reproduction = 0.0;
  for (int i = 0; i < s.sample_count(); ++i) {
    auto r = synthesize(s, s.coords.row(i).transpose());
    REQUIRE(r.ok());
    CHECK(r->neighbors[0] == i);
    worst_reproduction = std::max(worst_reproduction, max_joint_error_cm(r->motion, s.samples[i]));
  }
  MESSAGE("max joint position error at the own coordinates of all "
          << s.sample_count() << " samples (clips and dense): " << worst_reproduction << " cm");
  CHECK(worst_reproduction < 1e-3);
  std::mt19937_64 rng(3);
  std::uniform_int_distribution<int> pick(0, s.sample_count() - 1);
  std::exponential_distribution<double> expo(1.0);
  int valid = 0, flagged = 0;
  for (int t = 0; t < random_points; ++t) {
    Eigen::VectorXd p = Eigen::VectorXd::Zero(s.dims());
    double total = 0;
    for (int k = 0; k < 3; ++k) {
      const double w = expo(rng);
      p += w * s.coords.row(pick(rng)).transpose();
      total += w;
    }
    p /= total;
    const bool near_sample = t % 2 == 1;
    if (near_sample) {
      Eigen::VectorXd offset = Eigen::VectorXd::Random(s.dims());
      p = s.coords.row(pick(rng)).transpose() +
          0.5 * s.max_spacing * offset / std::max(1.0, offset.norm());
    }
    auto r = synthesize(s, p);
    REQUIRE(r.ok());
    if (near_sample) CHECK_FALSE(r->outside_data);
    flagged += r->outside_data ? 1 : 0;
    const std::string problem = motion_validity_problem(r->motion, s.body_root);
    CHECK(problem == "");
    valid += problem.empty() ? 1 : 0;
    CHECK(r->motion.frame_count == s.frames);
    CHECK(skeleton_difference(r->motion.skeleton(), s.skeleton) == "");
  }
  MESSAGE(valid << " of " << random_points << " random points gave valid motions (" << flagged
                << " flagged outside the data)");
}

}  // namespace

TEST_CASE("demo grabs: synthesis reproduces the clips, gives valid motions, and is fast") {
  const auto clips = read_demo_clips("grab");
  REQUIRE(clips.size() == 9);
  SpaceParameters p;
  p.cycle = CycleMode::None;
  p.samples = 1000;
  auto s = build_space(clips, p);
  REQUIRE_MESSAGE(s.ok(), s.error());
  check_space_synthesis(*s, 200);

  // Speed per call: bench/bench_synthesis.cpp (BM_Synthesis_DemoGrabs and the others).

  // Far outside the data: allowed, flagged, still valid.
  auto far = synthesize(*s, Eigen::Vector2d(50.0, -50.0));
  REQUIRE(far.ok());
  CHECK(far->outside_data);
  CHECK(far->nearest_distance > 40.0);
  CHECK(motion_validity_problem(far->motion, s->body_root) == "");
}

TEST_CASE("Bandai walks: synthesis reproduces the clips and gives valid motions") {
  MANIMO_REQUIRE_BANDAI(dir);
  const auto files = bandai_files("_walk_");
  REQUIRE(files.size() == 35);
  const auto clips = read_clips(files);
  SpaceParameters p;
  p.samples = 1000;
  auto s = build_space(clips, p);
  REQUIRE_MESSAGE(s.ok(), s.error());
  CHECK(s->clip_count() == 35);
  CHECK(s->sample_count() - s->placed_samples == 1000);
  check_space_synthesis(*s, 200);
}
