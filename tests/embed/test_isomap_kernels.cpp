// The row-reusing all-pairs Dijkstra against independent references: Floyd-Warshall on small
// graphs (integer weights, so every path ties with many others), plain Dijkstra per source on
// a Swiss roll's k-NN graph, disconnected graphs, and bitwise determinism. Also the one-pass
// k-NN selection and the centred-Gram products of classical MDS against dense references.
#include <doctest/doctest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <limits>
#include <random>

#include "core/embed/geodesic.h"
#include "core/embed/isomap.h"
#include "core/embed/mds.h"
#include "core/embed/neighbor_graph.h"
#include "core/embed/simd_kernels.h"
#include "point_sets.h"
#include "procrustes.h"

using namespace manimo;

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

// Random undirected graph with integer weights 1..3 in CSR form; `parts` > 1 splits the nodes
// into that many groups with no edge between groups.
NeighborGraph random_graph(int n, int edges, int parts, unsigned seed) {
  std::mt19937 rng(seed);
  Eigen::MatrixXd w = Eigen::MatrixXd::Constant(n, n, kInf);
  for (int e = 0; e < edges; ++e) {
    const int a = static_cast<int>(rng() % n), b = static_cast<int>(rng() % n);
    if (a == b || a % parts != b % parts) continue;
    w(a, b) = w(b, a) = 1.0 + static_cast<double>(rng() % 3);
  }
  NeighborGraph g;
  g.node_count = n;
  g.offsets.assign(1, 0);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j)
      if (std::isfinite(w(i, j))) {
        g.targets.push_back(j);
        g.weights.push_back(w(i, j));
      }
    g.offsets.push_back(static_cast<int>(g.targets.size()));
  }
  return g;
}

Eigen::MatrixXd floyd_warshall(const NeighborGraph& g) {
  const int n = g.node_count;
  Eigen::MatrixXd d = Eigen::MatrixXd::Constant(n, n, kInf);
  for (int i = 0; i < n; ++i) {
    d(i, i) = 0;
    for (int e = g.offsets[i]; e < g.offsets[i + 1]; ++e)
      d(i, g.targets[e]) = std::min(d(i, g.targets[e]), g.weights[e]);
  }
  for (int m = 0; m < n; ++m)
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) d(i, j) = std::min(d(i, j), d(i, m) + d(m, j));
  return d;
}

Eigen::MatrixXd swiss_roll_distances(int n, unsigned seed) {
  const Eigen::MatrixXd p = test::swiss_roll(n, seed);
  Eigen::MatrixXd d(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) d(i, j) = (p.row(i) - p.row(j)).norm();
  return d;
}
}  // namespace

TEST_CASE("geodesic_distances equals Floyd-Warshall on tie-heavy integer graphs") {
  // Sizes across the chunks of 8 sources and the 3 chunks a chunk does not wait for; 300 on
  // threads; 3 parts = disconnected.
  for (int n : {1, 2, 7, 8, 9, 31, 32, 33, 63, 64, 65, 150, 200, 300})
    for (int parts : {1, 3}) {
      CAPTURE(n);
      CAPTURE(parts);
      const NeighborGraph g = random_graph(n, 4 * n, parts, static_cast<unsigned>(n * 7 + parts));
      const Eigen::MatrixXd ref = floyd_warshall(g);
      const Eigen::MatrixXd got = geodesic_distances(g);
      REQUIRE(got.rows() == n);
      for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
          if (std::isinf(ref(i, j))) {
            REQUIRE(std::isinf(got(i, j)));
          } else {
            REQUIRE(got(i, j) == ref(i, j));  // integer sums: exact
          }
          REQUIRE(got(i, j) == got(j, i));
        }
    }
}

TEST_CASE("geodesic_distances equals plain Dijkstra from every source on a Swiss roll k-NN graph") {
  const int n = 700;
  const NeighborGraph g = knn_graph(swiss_roll_distances(n, 3), 8);
  const Eigen::MatrixXd got = geodesic_distances(g);
  double worst = 0;
  for (int s = 0; s < n; ++s) {
    const Eigen::VectorXd row = geodesic_row(g, s);
    for (int i = 0; i < n; ++i)
      worst = std::max(worst, std::abs(row[i] - got(i, s)) / row.maxCoeff());
  }
  CHECK(worst < 1e-12);
  CHECK((got - got.transpose()).cwiseAbs().maxCoeff() == 0.0);
  CHECK(got.diagonal().cwiseAbs().maxCoeff() == 0.0);
  // The sources run on two threads; the result must not depend on their timing.
  const Eigen::MatrixXd again = geodesic_distances(g);
  CHECK((again.array() == got.array()).all());
}

TEST_CASE("knn_graph's one-pass selection equals sorting every row, ties to the lower index") {
  std::mt19937 rng(5);
  const int n = 120;
  Eigen::MatrixXd d(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j <= i; ++j)
      d(i, j) = d(j, i) = i == j ? 0.0 : static_cast<double>(rng() % 6 + 1);
  for (int k : {1, 3, 8, 119}) {
    const NeighborGraph g = knn_graph(d, k);
    std::vector<std::vector<int>> expect(n);
    for (int i = 0; i < n; ++i) {
      std::vector<int> others;
      for (int j = 0; j < n; ++j)
        if (j != i) others.push_back(j);
      std::stable_sort(others.begin(), others.end(),
                       [&](int a, int b) { return d(i, a) < d(i, b); });
      for (int h = 0; h < k; ++h) {
        expect[i].push_back(others[h]);
        expect[others[h]].push_back(i);
      }
    }
    for (int i = 0; i < n; ++i) {
      std::sort(expect[i].begin(), expect[i].end());
      expect[i].erase(std::unique(expect[i].begin(), expect[i].end()), expect[i].end());
      const std::vector<int> got(g.targets.begin() + g.offsets[i],
                                 g.targets.begin() + g.offsets[i + 1]);
      REQUIRE(got == expect[i]);
    }
  }
}

TEST_CASE("knn_graph_of_points equals knn_graph of the Euclidean distances") {
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(-1, 1);
  Eigen::MatrixXd p(400, 3);
  for (int i = 0; i < p.rows(); ++i) p.row(i) << u(rng), u(rng), u(rng);
  Eigen::MatrixXd d(p.rows(), p.rows());
  for (int i = 0; i < p.rows(); ++i)
    for (int j = 0; j < p.rows(); ++j) d(i, j) = (p.row(i) - p.row(j)).norm();
  const NeighborGraph a = knn_graph(d, 7), b = knn_graph_of_points(p, 7);
  CHECK(a.offsets == b.offsets);
  CHECK(a.targets == b.targets);
  for (size_t e = 0; e < a.weights.size(); ++e)
    REQUIRE(b.weights[e] == doctest::Approx(a.weights[e]).epsilon(1e-14));
}

TEST_CASE("ISOMAP taking its distance matrix over gives bitwise the same result") {
  Eigen::MatrixXd d = swiss_roll_distances(300, 5);
  const NeighborGraph g = knn_graph(d, 8);
  CHECK(geodesic_distances(g, Eigen::MatrixXd(d)) == geodesic_distances(g));
  CHECK(geodesic_distances(g, Eigen::MatrixXd(7, 3)) == geodesic_distances(g));  // wrong size
  IsomapOptions o;
  o.neighbors = 8;
  auto copied = isomap(d, o);
  auto taken = isomap(std::move(d), o);
  REQUIRE(copied);
  REQUIRE(taken);
  CHECK(d.size() == 0);  // its storage now holds the geodesics
  CHECK(taken->geodesic == copied->geodesic);
  CHECK(taken->coords == copied->coords);
  CHECK(taken->residual_variance == copied->residual_variance);
}

TEST_CASE("classical_mds without a stored Gram matrix equals a dense eigen-decomposition") {
  const Eigen::MatrixXd g = geodesic_distances(knn_graph(swiss_roll_distances(500, 4), 8));
  auto r = classical_mds(g, 2, 5);
  REQUIRE(r);
  const Eigen::MatrixXd b = double_centred_gram(g);
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> dense(b);
  const int n = static_cast<int>(g.rows());
  Eigen::MatrixXd ref(n, 2);
  for (int k = 0; k < 5; ++k)
    CHECK(r->eigenvalues[k] == doctest::Approx(dense.eigenvalues()[n - 1 - k]).epsilon(1e-9));
  for (int k = 0; k < 2; ++k)
    ref.col(k) = std::sqrt(dense.eigenvalues()[n - 1 - k]) * dense.eigenvectors().col(n - 1 - k);
  CHECK(manimo::test::procrustes_error(ref, r->coords) < 1e-9);
}

TEST_CASE("residual_variances in one pass equals residual_variance for each dimension") {
  int n = 200;
  SUBCASE("one thread") {}
  SUBCASE("the pieces on threads") { n = 600; }
  CAPTURE(n);
  const Eigen::MatrixXd g = geodesic_distances(knn_graph(swiss_roll_distances(n, 6), 6));
  auto r = classical_mds(g, 4, 4);
  REQUIRE(r);
  const std::vector<double> all = residual_variances(g, r->coords);
  REQUIRE(all.size() == 4);
  for (int d = 1; d <= 4; ++d) {
    // Independent: Pearson's r from two passes (means first).
    double mx = 0, my = 0, count = 0;
    for (int j = 0; j < g.cols(); ++j)
      for (int i = j + 1; i < g.rows(); ++i) {
        mx += g(i, j);
        my += (r->coords.row(i).head(d) - r->coords.row(j).head(d)).norm();
        ++count;
      }
    mx /= count;
    my /= count;
    double sxy = 0, sxx = 0, syy = 0;
    for (int j = 0; j < g.cols(); ++j)
      for (int i = j + 1; i < g.rows(); ++i) {
        const double x = g(i, j) - mx,
                     y = (r->coords.row(i).head(d) - r->coords.row(j).head(d)).norm() - my;
        sxy += x * y;
        sxx += x * x;
        syy += y * y;
      }
    CHECK(all[d - 1] == doctest::Approx(1 - sxy * sxy / (sxx * syy)).epsilon(1e-9));
    CHECK(residual_variance(g, r->coords.leftCols(d)) ==
          doctest::Approx(all[d - 1]).epsilon(1e-12));
  }
}

TEST_CASE("the run-time dispatched SIMD kernels give bitwise the portable results") {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0, 10);
  for (long m : {0L, 1L, 7L, 8L, 9L, 100L, 1001L}) {
    CAPTURE(m);
    std::vector<double> c(m), x(m), y1(m), y2(m), d1(m), d2(m), row(m);
    for (long i = 0; i < m; ++i) {
      c[i] = u(rng);
      x[i] = u(rng) - 5;
      y1[i] = y2[i] = u(rng);
      d1[i] = d2[i] = u(rng) * 3;
      row[i] = u(rng);
    }
    const double s1 = squared_column_product(c.data(), x.data(), y1.data(), m, 0.7);
    const double s2 = squared_column_product_portable(c.data(), x.data(), y2.data(), m, 0.7);
    CHECK(s1 == s2);
    CHECK(y1 == y2);
    double plain = 0;  // and the product itself, summed the plain way
    for (long i = 0; i < m; ++i) plain += c[i] * c[i] * x[i];
    CHECK(s1 == doctest::Approx(plain).epsilon(1e-12));
    min_plus_row(d1.data(), row.data(), 2.5, m);
    min_plus_row_portable(d2.data(), row.data(), 2.5, m);
    CHECK(d1 == d2);
    for (long i = 0; i < m; ++i) CHECK(d1[i] <= 2.5 + row[i]);
  }
}
