// Graph geodesics (core/embed/geodesic.h): shortest paths worked out by hand on small
// graphs, polylines whose geodesics are their arc lengths, and disconnected graphs.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/embed/geodesic.h"
#include "core/embed/neighbor_graph.h"
#include "point_sets.h"

using namespace manimo;
using manimo::test::euclidean;

namespace {
constexpr double kPi = 3.14159265358979323846;
}

TEST_CASE("shortest paths on a small graph match the ones worked out by hand") {
  // A square 0(0,0) 1(1,0) 2(1,1) 3(0,1) and a far node 4(3,0.5) nearest to 1 and 2.
  // k = 2: every square corner links its two square neighbours; 4 links 1 and 2.
  Eigen::MatrixXd p(5, 2);
  p << 0, 0, 1, 0, 1, 1, 0, 1, 3, 0.5;
  const NeighborGraph g = knn_graph(euclidean(p), 2);
  const Eigen::MatrixXd d = geodesic_distances(g);
  const double to4 = std::sqrt(4.0 + 0.25);  // |1-4| = |2-4|
  CHECK(d(0, 2) == doctest::Approx(2.0));    // round the square, not the diagonal
  CHECK(d(1, 3) == doctest::Approx(2.0));
  CHECK(d(0, 4) == doctest::Approx(1.0 + to4));
  CHECK(d(3, 4) == doctest::Approx(1.0 + to4));
  CHECK(d(1, 4) == doctest::Approx(to4));
  for (int i = 0; i < 5; ++i) {
    CHECK(d(i, i) == 0.0);
    for (int j = 0; j < 5; ++j) CHECK(d(i, j) == d(j, i));
  }
}

TEST_CASE("a geodesic is never longer than a direct edge and obeys the triangle inequality") {
  const Eigen::MatrixXd p = test::random_points(40, 3, 11);
  const Eigen::MatrixXd e = euclidean(p);
  const NeighborGraph g = knn_graph(e, 5);
  REQUIRE(connected_components(g) == 1);
  const Eigen::MatrixXd d = geodesic_distances(g);
  for (int i = 0; i < g.node_count; ++i)
    for (int k = g.offsets[i]; k < g.offsets[i + 1]; ++k)
      CHECK(d(i, g.targets[k]) <= g.weights[k] + 1e-15);
  for (int i = 0; i < 40; ++i)
    for (int j = 0; j < 40; ++j) {
      CHECK(d(i, j) >= e(i, j) - 1e-12);  // no path beats the straight line
      for (int k = 0; k < 40; k += 7) CHECK(d(i, j) <= d(i, k) + d(k, j) + 1e-12);
    }
}

TEST_CASE("geodesic distances along a polyline are its arc lengths") {
  // Points on a half circle with growing steps, k = 1: every point's nearest is the one
  // before it, so the graph is the polyline and geodesics are sums of its chords.
  const int n = 40;
  Eigen::MatrixXd p(n, 2);
  std::vector<double> arc(n, 0.0);
  for (int i = 0; i < n; ++i) {
    const double a = kPi * std::pow(i / (n - 1.0), 1.3);
    p.row(i) << std::cos(a), std::sin(a);
    if (i > 0) arc[i] = arc[i - 1] + (p.row(i) - p.row(i - 1)).norm();
  }
  const Eigen::MatrixXd g = geodesic_distances(knn_graph(euclidean(p), 1));
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      CHECK(g(i, j) == doctest::Approx(std::abs(arc[i] - arc[j])).epsilon(1e-12));
}

TEST_CASE("geodesics between components are infinite") {
  Eigen::MatrixXd p(4, 1);
  p << 0, 1, 10, 11;
  const Eigen::MatrixXd g = geodesic_distances(knn_graph(euclidean(p), 1));
  CHECK(g(0, 1) == 1.0);
  CHECK(g(2, 3) == 1.0);
  CHECK(std::isinf(g(0, 2)));
  CHECK(std::isinf(g(3, 1)));
}

TEST_CASE("a graph of one node has a zero geodesic to itself") {
  CHECK(geodesic_distances(knn_graph(Eigen::MatrixXd::Zero(1, 1), 5))(0, 0) == 0.0);
}

TEST_CASE("a breadth-first renumbering keeps every shortest-path length, bit for bit") {
  // Two components (points 0..59 near the origin, 60..89 far away), numbered at random.
  Eigen::MatrixXd p = test::random_points(90, 3, 5);
  p.bottomRows(30).array() += 100.0;
  const NeighborGraph g = knn_graph(euclidean(p), 4);
  const RenumberedGraph r = breadth_first_renumbered(g);
  REQUIRE(r.order.size() == 90);
  std::vector<int> seen(90, 0);
  for (int p_new = 0; p_new < 90; ++p_new) {
    ++seen[r.order[p_new]];
    CHECK(r.position[r.order[p_new]] == p_new);
  }
  CHECK(std::count(seen.begin(), seen.end(), 1) == 90);  // a permutation
  CHECK(r.graph.edge_count() == g.edge_count());
  // Breadth-first: node 0 first, and each later node of a component is a neighbour of an
  // earlier one.
  CHECK(r.order[0] == 0);
  for (int v = 1; v < 90; ++v) {
    bool has_earlier = false;
    for (int e = r.graph.offsets[v]; e < r.graph.offsets[v + 1]; ++e)
      has_earlier = has_earlier || r.graph.targets[e] < v;
    const bool starts_component = !has_earlier;
    if (starts_component) CHECK(std::isinf(geodesic_row(r.graph, 0)[v]));
  }
  for (int source : {0, 17, 59, 60, 89}) {
    const Eigen::VectorXd direct = geodesic_row(g, source);
    const Eigen::VectorXd local = geodesic_row(r.graph, r.position[source]);
    for (int v = 0; v < 90; ++v) CHECK(local[r.position[v]] == direct[v]);
  }
}

TEST_CASE("a search reusing known rows gives plain Dijkstra's lengths") {
  const Eigen::MatrixXd p = test::random_points(400, 3, 21);
  const NeighborGraph g = knn_graph(euclidean(p), 5);
  // The rows of every 7th node are known (as earlier landmarks' would be).
  std::vector<Eigen::VectorXd> rows(400);
  std::vector<const double*> known(400, nullptr);
  for (int u = 0; u < 400; u += 7) {
    rows[u] = geodesic_row(g, u);
    known[u] = rows[u].data();
  }
  double worst = 0;
  for (int source : {0, 3, 7, 200, 399}) {  // known and unknown sources
    const Eigen::VectorXd direct = geodesic_row(g, source);
    const Eigen::VectorXd reused = geodesic_row_reusing(g, source, known);
    REQUIRE(direct.allFinite());
    for (int v = 0; v < 400; ++v)
      worst = std::max(worst, std::abs(reused[v] - direct[v]) / std::max(direct[v], 1e-300));
    CHECK(reused[source] == 0.0);
  }
  CHECK(worst < 1e-12);
  // Without known rows it is plain Dijkstra, bit for bit.
  const std::vector<const double*> none(400, nullptr);
  CHECK((geodesic_row_reusing(g, 11, none).array() == geodesic_row(g, 11).array()).all());
}
