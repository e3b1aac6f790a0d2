// ISOMAP (core/embed/isomap.h) and feature distances on synthetic data whose answers are
// known independently: planar point sets it must recover up to rigid motion, a Swiss roll
// it must unroll, and the error cases. Graph, geodesic and MDS pieces have their own tests.
#include <doctest/doctest.h>

#include <chrono>
#include <cmath>
#include <random>

#include "core/embed/features.h"
#include "core/embed/geodesic.h"
#include "core/embed/isomap.h"
#include "core/embed/mds.h"
#include "core/embed/neighbor_graph.h"
#include "point_sets.h"
#include "procrustes.h"

using namespace manimo;
using manimo::test::euclidean;
using manimo::test::procrustes_error;
using manimo::test::random_points;

namespace {
constexpr double kPi = 3.14159265358979323846;

// Swiss roll: (t, h) on a sheet, rolled as (t cos t, h, t sin t); the unrolled coordinates
// are (arc length of the spiral at t, h).
struct SwissRoll {
  Eigen::MatrixXd points, unrolled;
};
SwissRoll swiss_roll(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> ut(1.5 * kPi, 4.5 * kPi), uh(0, 20);
  SwissRoll s{Eigen::MatrixXd(n, 3), Eigen::MatrixXd(n, 2)};
  auto arc = [](double t) { return 0.5 * (t * std::sqrt(1 + t * t) + std::asinh(t)); };
  for (int i = 0; i < n; ++i) {
    const double t = ut(rng), h = uh(rng);
    s.points.row(i) << t * std::cos(t), h, t * std::sin(t);
    s.unrolled.row(i) << arc(t), h;
  }
  return s;
}
}  // namespace

TEST_CASE("pairwise_distances matches direct differences, symmetric, exact zero diagonal") {
  const Eigen::MatrixXd x = random_points(300, 40, 1) * 3.0;  // > one 256-row tile
  const Eigen::MatrixXd d = pairwise_distances(x);
  const Eigen::MatrixXd ref = euclidean(x);
  CHECK((d - ref).cwiseAbs().maxCoeff() < 1e-12);
  CHECK((d - d.transpose()).cwiseAbs().maxCoeff() == 0.0);
  CHECK(d.diagonal().cwiseAbs().maxCoeff() == 0.0);
  CHECK(d.minCoeff() >= 0.0);
}

TEST_CASE("pairwise_distances keeps small distances between near-duplicate rows accurate") {
  Eigen::MatrixXd x = random_points(4, 500, 2) * 100.0;
  x.row(1) = x.row(0);
  x(1, 7) += 1e-7;  // |x| ~ 1300: the Gram formula alone would lose these digits
  const Eigen::MatrixXd d = pairwise_distances(x);
  CHECK(d(0, 1) == doctest::Approx(1e-7).epsilon(1e-6));
  CHECK(d(1, 0) == d(0, 1));
}

TEST_CASE("ISOMAP of exactly embeddable data: complete graph, residual variance 0 at d = 2") {
  const Eigen::MatrixXd p = random_points(25, 2, 5);
  IsomapOptions o;
  o.neighbors = 24;  // complete graph: geodesics are the Euclidean distances
  auto r = isomap(euclidean(p), o);
  REQUIRE(r.ok());
  CHECK(procrustes_error(p, r->coords) < 1e-10);
  REQUIRE(r->residual_variance.size() == 5);
  CHECK(r->residual_variance[1] < 1e-12);
  CHECK(r->residual_variance[0] > 0.01);  // one axis cannot hold a 2-D cloud
  CHECK(r->neighbors_used == 24);
  CHECK(r->components_at_start == 1);
  CHECK(r->notes.empty());
}

TEST_CASE("ISOMAP unrolls a Swiss roll") {
  const SwissRoll s = swiss_roll(800, 6);
  IsomapOptions o;
  o.neighbors = 10;
  auto r = isomap(euclidean(s.points), o);
  REQUIRE(r.ok());
  const double err = procrustes_error(s.unrolled, r->coords);
  MESSAGE("Swiss roll (800 points, k = 10): Procrustes error ", err, ", residual variance d=1..3 ",
          r->residual_variance[0], " ", r->residual_variance[1], " ", r->residual_variance[2]);
  CHECK(err < 0.05);
  CHECK(r->residual_variance[1] < 0.01);
  CHECK(r->residual_variance[0] > 10 * r->residual_variance[1]);  // the roll is 2-D
  // Classical MDS of the same points (no graph) cannot unroll it.
  auto flat = classical_mds(euclidean(s.points), 2);
  REQUIRE(flat.ok());
  CHECK(procrustes_error(s.unrolled, flat->coords) > 0.3);
}

TEST_CASE("ISOMAP raises k until the graph connects and says so") {
  Eigen::MatrixXd p(8, 1);
  p << 0, 1, 2, 3, 50, 51, 52, 53;
  IsomapOptions o;
  o.dims = 1;
  o.neighbors = 2;
  auto r = isomap(euclidean(p), o);
  REQUIRE(r.ok());
  CHECK(r->components_at_start == 2);
  CHECK(r->neighbors_used == 4);
  REQUIRE(r->notes.size() == 1);
  CHECK(r->notes[0] == "graph had 2 components at k=2; raised k to 4");
  CHECK(r->coords.allFinite());

  o.raise_k_until_connected = false;
  auto e = isomap(euclidean(p), o);
  REQUIRE_FALSE(e.ok());
  CHECK(e.error() ==
        "ISOMAP: the 2-nearest-neighbour graph has 2 connected components; use a larger k");
}

TEST_CASE("ISOMAP finds the smallest k that connects the graph") {
  // Two clusters of 10 points: a point's 10th nearest neighbour is the first in the other
  // cluster, so k = 10 is the smallest connecting k, whatever k the search starts from.
  Eigen::MatrixXd p(20, 1);
  for (int i = 0; i < 10; ++i) {
    p(i, 0) = i * (1.0 + 0.01 * i);
    p(10 + i, 0) = 1000 + i * (1.0 + 0.02 * i);
  }
  for (int start : {1, 2, 3, 5, 9}) {
    IsomapOptions o;
    o.dims = 1;
    o.neighbors = start;
    auto r = isomap(euclidean(p), o);
    REQUIRE(r.ok());
    CHECK(r->neighbors_used == 10);
    CHECK(r->components_at_start == 2);
    CHECK(r->notes.back() ==
          "graph had 2 components at k=" + std::to_string(start) + "; raised k to 10");
  }
}

TEST_CASE("ISOMAP on an epsilon graph; a disconnected one is an error naming the components") {
  Eigen::MatrixXd p(9, 1);
  p << 0, 1, 2, 10, 11, 12, 20, 21, 22;
  IsomapOptions o;
  o.dims = 1;
  o.epsilon = 1.5;
  auto e = isomap(euclidean(p), o);
  REQUIRE_FALSE(e.ok());
  CHECK(e.error() ==
        "ISOMAP: the epsilon graph (epsilon 1.5) has 3 connected components; use a larger epsilon "
        "or --neighbors");
  o.epsilon = 8.5;
  auto r = isomap(euclidean(p), o);
  REQUIRE(r.ok());
  CHECK(r->epsilon_used == 8.5);
  CHECK(r->neighbors_used == 0);
  // Along a line the geodesic is the distance itself: a perfect 1-D embedding.
  CHECK(procrustes_error(p, r->coords) < 1e-10);
}

TEST_CASE("ISOMAP of a non-Euclidean metric: negative eigenvalues give zero coordinates, no NaN") {
  // The hop metric of a 6-cycle has no Euclidean embedding: B's eigenvalues are
  // 6, 6, 1.5, 0, -2, -2 (computed independently with numpy).
  Eigen::MatrixXd d(6, 6);
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) d(i, j) = std::min(std::abs(i - j), 6 - std::abs(i - j));
  IsomapOptions o;
  o.dims = 5;
  o.neighbors = 5;
  auto r = isomap(d, o);
  REQUIRE(r.ok());
  CHECK(r->coords.allFinite());
  REQUIRE(r->eigenvalues.size() == 5);
  CHECK(r->eigenvalues[0] == doctest::Approx(6));
  CHECK(r->eigenvalues[1] == doctest::Approx(6));
  CHECK(r->eigenvalues[2] == doctest::Approx(1.5));
  CHECK(std::abs(r->eigenvalues[3]) < 1e-9);
  CHECK(r->eigenvalues[4] == doctest::Approx(-2));
  CHECK(r->coords.col(4).norm() == 0.0);
  bool noted = false;
  for (const auto& n : r->notes)
    noted |= n == "eigenvalue 5 is -2 (not positive): coordinate 5 is zero";
  CHECK(noted);
  for (double v : r->residual_variance) CHECK(std::isfinite(v));
}

TEST_CASE("ISOMAP input errors are one clear line") {
  IsomapOptions o;
  CHECK(isomap(Eigen::MatrixXd::Zero(2, 2), o).error() ==
        "ISOMAP in 2 dimensions needs at least 3 clips, got 2");
  o.dims = 4;
  CHECK(isomap(Eigen::MatrixXd::Zero(4, 4), o).error() ==
        "ISOMAP in 4 dimensions needs at least 5 clips, got 4");
  o.dims = 2;
  Eigen::MatrixXd d = euclidean(random_points(5, 2, 7));
  CHECK(isomap(d.leftCols(4), o).error() == "ISOMAP needs a square distance matrix, got 5 x 4");
  Eigen::MatrixXd bad = d;
  bad(1, 2) = std::nan("");
  CHECK(isomap(bad, o).error() == "ISOMAP: distance (1, 2) is not finite");
  bad = d;
  bad(3, 0) += 1.0;
  CHECK(isomap(bad, o).error() == "ISOMAP: the distance matrix is not symmetric at (3, 0)");
  bad = d;
  bad(2, 4) = bad(4, 2) = -1.0;
  CHECK(isomap(bad, o).error() == "ISOMAP: distance (4, 2) is negative (-1)");
  CHECK(isomap(Eigen::MatrixXd::Zero(5, 5), o).error() ==
        "ISOMAP: all 5 clips have identical features; nothing to embed");
  o.dims = 0;
  CHECK(isomap(d, o).error() == "ISOMAP needs at least 1 dimension, got 0");
}

TEST_CASE("ISOMAP with the smallest sets Spectra allows") {
  // n = dims + 1 points: every pair is an edge with k = n - 1 and MDS needs n - 1 eigenpairs.
  const Eigen::MatrixXd p = random_points(3, 2, 8);
  auto r = isomap(euclidean(p), IsomapOptions{});
  REQUIRE(r.ok());
  CHECK(r->neighbors_used == 2);
  CHECK(procrustes_error(p, r->coords) < 1e-10);
  CHECK(r->residual_variance.size() == 2);
}

TEST_CASE("timing: pairwise distances and ISOMAP of 2000 samples of dimension 2100") {
  // The size of a dense-resampled walk space (20 joints x 3 x 35 frames).
  std::mt19937 rng(9);
  std::normal_distribution<double> nd(0, 1);
  // Samples on a smooth 2-D family in feature space, with a little noise.
  const int n = 2000, dim = 2100;
  Eigen::MatrixXd basis(4, dim);
  for (int k = 0; k < 4; ++k)
    for (int j = 0; j < dim; ++j) basis(k, j) = nd(rng);
  Eigen::MatrixXd x(n, dim);
  std::uniform_real_distribution<double> u(0, 1);
  for (int i = 0; i < n; ++i) {
    const double a = u(rng), b = u(rng);
    x.row(i) = std::cos(2 * a) * basis.row(0) + std::sin(2 * a) * basis.row(1) + b * basis.row(2);
    for (int j = 0; j < dim; ++j) x(i, j) += 0.01 * nd(rng);
  }
  using clock = std::chrono::steady_clock;
  const auto t0 = clock::now();
  const Eigen::MatrixXd d = pairwise_distances(x);
  const auto t1 = clock::now();
  auto r = isomap(d, IsomapOptions{});
  const auto t2 = clock::now();
  REQUIRE(r.ok());
  const double pd_s = std::chrono::duration<double>(t1 - t0).count();
  const double iso_s = std::chrono::duration<double>(t2 - t1).count();
  MESSAGE("n = 2000, dim = 2100: pairwise_distances ", pd_s, " s, isomap (k = ", r->neighbors_used,
          ") ", iso_s, " s; residual variance d=2: ", r->residual_variance[1]);
  CHECK(r->coords.allFinite());
  CHECK(r->residual_variance[1] < 0.05);
}

TEST_CASE("the distances of one row are a zero 1 x 1 matrix") {
  CHECK(pairwise_distances(Eigen::MatrixXd::Ones(1, 3))(0, 0) == 0.0);
}

TEST_CASE("isomap and the geodesics stop on the cancel flag with the cancelled error") {
  std::mt19937 rng(3);
  std::normal_distribution<double> g;
  Eigen::MatrixXd x(300, 3);
  for (int i = 0; i < x.rows(); ++i)
    for (int j = 0; j < 3; ++j) x(i, j) = g(rng);
  const Eigen::MatrixXd d = pairwise_distances(x);
  std::atomic<bool> cancel{true};
  IsomapOptions o;
  o.cancel = &cancel;
  const auto r = isomap(d, o);
  REQUIRE_FALSE(r.ok());
  CHECK(r.error() == std::string(kCancelledError));
  // The geodesics skip every remaining source once cancelled: nothing is computed.
  const NeighborGraph graph = knn_graph(d, 8);
  const Eigen::MatrixXd partial = geodesic_distances(graph, &cancel);
  CHECK(partial.rows() == 300);
  cancel = false;
  CHECK(isomap(d, o).ok());
}
