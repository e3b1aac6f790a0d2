// Dense resampling (paper section 3.1) on synthetic data.
#include <doctest/doctest.h>

#include <algorithm>
#include <random>

#include "core/space/resample.h"
#include "synthetic_motion.h"

using namespace manimo;
using namespace manimo::test;

namespace {
Eigen::MatrixXd random_points(int n, int d, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::MatrixXd m(n, d);
  for (int i = 0; i < n; ++i)
    for (int c = 0; c < d; ++c) m(i, c) = u(rng);
  return m;
}
double min_pairwise(const Eigen::MatrixXd& c, int from) {
  double best = 1e300;
  for (int i = from; i < c.rows(); ++i)
    for (int j = 0; j < i; ++j) best = std::min(best, (c.row(i) - c.row(j)).norm());
  return best;
}

// `n0` random points in [-1, 1]^d grown to `target` samples: coordinates and recipes only.
struct ResampledPoints {
  Eigen::MatrixXd coords;
  std::vector<SampleRecipe> recipes;
};
ResampledPoints resample_random_points(int n0, int d, std::uint64_t seed, int target) {
  ResampledPoints out{random_points(n0, d, seed), {}};
  std::vector<Motion> none;
  ResampleOptions o;
  o.target_samples = target;
  auto r = dense_resample(out.coords, none, out.recipes, 1, o);
  REQUIRE(r.ok());
  CHECK(r->reached_target);
  return out;
}

// Brute force, independent of the implementation: barycentric coordinates of y in the
// triangle (a, b, c).
Eigen::Vector3d barycentric(const Eigen::RowVector2d& y, const Eigen::RowVector2d& a,
                            const Eigen::RowVector2d& b, const Eigen::RowVector2d& c) {
  Eigen::Matrix2d t;
  t.col(0) = (b - a).transpose();
  t.col(1) = (c - a).transpose();
  const Eigen::Vector2d uv = t.inverse() * (y - a).transpose();
  return {1.0 - uv[0] - uv[1], uv[0], uv[1]};
}
}  // namespace

TEST_CASE("resampling reaches N, obeys eq. (3) and makes convex recipes") {
  Eigen::MatrixXd coords = random_points(20, 2, 1);
  const Eigen::MatrixXd original = coords;
  std::vector<Motion> none;
  std::vector<SampleRecipe> recipes;
  ResampleOptions o;
  o.target_samples = 500;
  auto r = dense_resample(coords, none, recipes, 1, o);
  REQUIRE(r.ok());
  CHECK(r->reached_target);
  CHECK(coords.rows() == 500);
  CHECK(recipes.size() == 480);
  CHECK(coords.topRows(20) == original);
  // Eq. (3): every new point was at least tau from all samples before it.
  for (int i = 20; i < 500; ++i)
    for (int j = 0; j < i; ++j)
      CHECK((coords.row(i) - coords.row(j)).norm() >= r->threshold - 1e-12);
  // Each new point is its recipe's convex combination of d+1 = 3 starting points.
  for (size_t i = 0; i < recipes.size(); ++i) {
    const auto& rec = recipes[i];
    REQUIRE(rec.sources.size() == 3);
    Eigen::RowVector2d y = Eigen::RowVector2d::Zero();
    double sum = 0;
    for (int k = 0; k < 3; ++k) {
      CHECK(rec.sources[k] < 20);
      CHECK(rec.weights[k] > 0.0);
      sum += rec.weights[k];
      y += rec.weights[k] * coords.row(rec.sources[k]);
    }
    CHECK(sum == doctest::Approx(1.0));
    CHECK((y - coords.row(20 + i)).norm() < 1e-12);
  }
  // The threshold: lambda * 0.5 * sqrt(hull area / N) in 2-D.
  CHECK(r->threshold == doctest::Approx(0.5 * std::sqrt(reachable_volume(original) / 500.0)));
  CHECK(min_pairwise(coords, 20) >= r->threshold - 1e-12);
}

TEST_CASE("new samples blend the starting samples over their Delaunay triangulation") {
  // One recipe per location: every new sample blends three starting samples whose
  // circumcircle holds no other starting sample, and no new sample lies inside the
  // triangle of a recipe with other sources (the triangles do not overlap).
  const int n0 = 20;
  const auto [coords, recipes] = resample_random_points(n0, 2, 7, 400);
  std::vector<std::vector<int>> triangles;
  for (const SampleRecipe& rec : recipes) {
    std::vector<int> t = rec.sources;
    std::sort(t.begin(), t.end());
    for (int v : t) CHECK(v < n0);
    if (std::find(triangles.begin(), triangles.end(), t) == triangles.end()) triangles.push_back(t);
  }
  INFO(triangles.size(), " distinct triangles");
  CHECK(triangles.size() >= 15);  // 20 random points: about 2n - 2 - hull = 30 Delaunay triangles
  for (const auto& t : triangles) {
    const Eigen::RowVector2d a = coords.row(t[0]), b = coords.row(t[1]), c = coords.row(t[2]);
    // Circumcentre from the perpendicular bisectors.
    Eigen::Matrix2d m;
    m.row(0) = 2.0 * (b - a);
    m.row(1) = 2.0 * (c - a);
    const Eigen::Vector2d rhs(b.squaredNorm() - a.squaredNorm(), c.squaredNorm() - a.squaredNorm());
    const Eigen::RowVector2d centre = (m.inverse() * rhs).transpose();
    const double radius = (centre - a).norm();
    for (int i = 0; i < n0; ++i)
      if (i != t[0] && i != t[1] && i != t[2]) CHECK((coords.row(i) - centre).norm() > radius);
  }
  for (size_t i = 0; i < recipes.size(); ++i) {
    std::vector<int> own = recipes[i].sources;
    std::sort(own.begin(), own.end());
    for (const auto& t : triangles) {
      if (t == own) continue;
      const Eigen::Vector3d w = barycentric(coords.row(n0 + static_cast<int>(i)), coords.row(t[0]),
                                            coords.row(t[1]), coords.row(t[2]));
      CHECK(w.minCoeff() < 1e-9);
    }
  }
}

TEST_CASE("in 1-D the new samples blend adjacent starting samples") {
  const int n0 = 12;
  const auto [coords, recipes] = resample_random_points(n0, 1, 9, 200);
  for (const SampleRecipe& rec : recipes) {
    REQUIRE(rec.sources.size() == 2);
    const double lo = std::min(coords(rec.sources[0], 0), coords(rec.sources[1], 0));
    const double hi = std::max(coords(rec.sources[0], 0), coords(rec.sources[1], 0));
    for (int i = 0; i < n0; ++i) CHECK(!(coords(i, 0) > lo && coords(i, 0) < hi));
  }
}

TEST_CASE("same seed -> identical coordinates and motions; other seed differs") {
  std::vector<Motion> base;
  Eigen::MatrixXd start(6, 2);
  for (int i = 0; i < 6; ++i) {
    start.row(i) << std::cos(i), std::sin(2 * i);
    base.push_back(chain_motion(20, 0.1 * i, 1.0 + 0.1 * i, 0.1 + 0.05 * i, 0.0));
  }
  auto run = [&](std::uint64_t seed, Eigen::MatrixXd& c, std::vector<Motion>& m) {
    c = start;
    m = base;
    std::vector<SampleRecipe> rec;
    ResampleOptions o;
    o.target_samples = 200;
    o.seed = seed;
    return dense_resample(c, m, rec, 1, o);
  };
  Eigen::MatrixXd c1, c2, c3;
  std::vector<Motion> m1, m2, m3;
  REQUIRE(run(42, c1, m1).ok());
  REQUIRE(run(42, c2, m2).ok());
  REQUIRE(run(43, c3, m3).ok());
  CHECK(c1.rows() == 200);
  CHECK(c1 == c2);
  CHECK(c1 != c3);
  REQUIRE(m1.size() == 200);
  for (size_t i = 0; i < m1.size(); ++i) CHECK(m1[i].rotations == m2[i].rotations);
  for (size_t i = 6; i < m1.size(); ++i) CHECK(motion_validity_problem(m1[i], 1) == "");
}

TEST_CASE("lambda range, too few samples, time limit, stall and cancel") {
  std::vector<Motion> none;
  std::vector<SampleRecipe> rec;
  Eigen::MatrixXd c = random_points(10, 2, 3);
  ResampleOptions o;
  o.target_samples = 100;
  o.lambda = 0.4;
  auto low = dense_resample(c, none, rec, 1, o);
  REQUIRE_FALSE(low.ok());
  CHECK(low.error() == "lambda must be between 0.5 and 3 (got 0.4)");
  o.lambda = 3.5;
  CHECK(dense_resample(c, none, rec, 1, o).error() == "lambda must be between 0.5 and 3 (got 3.5)");
  o.lambda = 1.0;
  Eigen::MatrixXd two = random_points(2, 2, 3);
  CHECK(dense_resample(two, none, rec, 1, o).error() ==
        "resampling in 2 dimensions needs at least 3 samples (got 2)");
  Eigen::MatrixXd eleven = random_points(20, 11, 3);
  CHECK(dense_resample(eleven, none, rec, 1, o).error() ==
        "resampling supports at most 10 dimensions (got 11)");

  // lambda = 3 asks for 3x the final spacing: fewer than N fit at first, tau shrinks
  // until N fit, and every point still respects the tau in force when it was accepted.
  Eigen::MatrixXd c3 = random_points(10, 2, 3);
  o.lambda = 3.0;
  o.target_samples = 1000;
  auto shrunk = dense_resample(c3, none, rec, 1, o);
  REQUIRE(shrunk.ok());
  CHECK(shrunk->reached_target);
  CHECK(shrunk->shrinks > 0);
  CHECK(shrunk->threshold ==
        doctest::Approx(shrunk->initial_threshold * std::pow(0.9, shrunk->shrinks)));
  CHECK(min_pairwise(c3, 10) >= shrunk->threshold - 1e-12);
  // Without shrinking the loop stops after max_idle_tries.
  Eigen::MatrixXd cs = random_points(10, 2, 3);
  o.patience = 0;
  o.max_idle_tries = 20000;
  auto stalled = dense_resample(cs, none, rec, 1, o);
  REQUIRE(stalled.ok());
  CHECK(stalled->stalled);
  CHECK_FALSE(stalled->reached_target);
  CHECK(cs.rows() < 1000);
  CHECK(cs.rows() == 10 + stalled->accepted);
  o.patience = 2000;

  Eigen::MatrixXd ct = random_points(10, 2, 3);
  o.time_limit_s = 0.0;
  o.lambda = 1.0;
  auto timed = dense_resample(ct, none, rec, 1, o);
  REQUIRE(timed.ok());
  CHECK(timed->hit_time_limit);

  std::atomic<bool> cancel{true};
  Eigen::MatrixXd cc = random_points(10, 2, 3);
  o.time_limit_s = 30;
  auto cancelled = dense_resample(cc, none, rec, 1, o, {}, &cancel);
  REQUIRE(cancelled.ok());
  CHECK(cancelled->cancelled);
  CHECK(cc.rows() == 10);
}

TEST_CASE("eq. (3) volume and spacing against hand values") {
  Eigen::MatrixXd square(5, 2);
  square << 0, 0, 2, 0, 2, 2, 0, 2, 1, 1;  // the centre point is inside the hull
  CHECK(reachable_volume(square) == doctest::Approx(4.0));
  Eigen::MatrixXd line(3, 1);
  line << 0.5, -1, 2;
  CHECK(reachable_volume(line) == doctest::Approx(3.0));
  CHECK(uniform_nearest_spacing(4.0, 100, 2) == doctest::Approx(0.5 * std::sqrt(0.04)));
  CHECK(uniform_nearest_spacing(3.0, 30, 1) == doctest::Approx(0.05));  // 1/(2 density)
  Eigen::MatrixXd collinear(3, 2);
  collinear << 0, 0, 1, 1, 2, 2;
  std::vector<Motion> none;
  std::vector<SampleRecipe> rec;
  ResampleOptions o;
  o.target_samples = 10;
  CHECK(
      dense_resample(collinear, none, rec, 1, o).error() ==
      "the samples span no 2-dimensional region (all on a lower-dimensional set); cannot resample");
}

TEST_CASE("resampling works in 1 and 3 dimensions") {
  for (int d : {1, 3}) {
    const ResampledPoints r = resample_random_points(12, d, 5, 300);
    CHECK(r.recipes.front().sources.size() == static_cast<size_t>(d + 1));
  }
}

TEST_CASE("start_samples: resampling goes on from a grown set, blending the first rows only") {
  const int n0 = 20;
  auto [coords, recipes] = resample_random_points(n0, 2, 7, 200);
  const Eigen::MatrixXd before = coords;
  std::vector<Motion> none;
  ResampleOptions o;
  o.target_samples = 400;
  o.seed = 8;
  o.start_samples = n0;
  auto r = dense_resample(coords, none, recipes, 1, o);
  REQUIRE_MESSAGE(r.ok(), r.error());
  CHECK(r->reached_target);
  REQUIRE(coords.rows() == 400);
  CHECK(coords.topRows(200) == before);  // the set it went on from is untouched
  for (size_t i = 180; i < recipes.size(); ++i)
    for (int src : recipes[i].sources) CHECK(src < n0);
  // Eq. (3) against every row, old and new: the new ones keep their distance from all.
  const double tau = r->threshold;
  for (int i = 200; i < 400; ++i)
    for (int j = 0; j < i; ++j) CHECK((coords.row(i) - coords.row(j)).norm() >= tau * (1 - 1e-12));
  o.start_samples = 2;  // fewer than d + 1
  o.target_samples = 500;
  CHECK_FALSE(dense_resample(coords, none, recipes, 1, o).ok());
}
