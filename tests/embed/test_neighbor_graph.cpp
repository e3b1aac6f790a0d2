// The ISOMAP neighbour graph (core/embed/neighbor_graph.h) on point sets small enough that
// the expected edges, degrees and components are written out by hand.
#include <doctest/doctest.h>

#include <algorithm>
#include <set>
#include <utility>
#include <vector>

#include "core/embed/neighbor_graph.h"
#include "point_sets.h"

using namespace manimo;
using manimo::test::euclidean;

namespace {
// The undirected edges as (low, high) pairs, checking each is stored in both directions
// with the same weight.
std::set<std::pair<int, int>> edges(const NeighborGraph& g) {
  std::set<std::pair<int, int>> out;
  REQUIRE(g.offsets.size() == static_cast<size_t>(g.node_count) + 1);
  for (int i = 0; i < g.node_count; ++i)
    for (int e = g.offsets[i]; e < g.offsets[i + 1]; ++e) {
      const int j = g.targets[e];
      bool back = false;
      for (int f = g.offsets[j]; f < g.offsets[j + 1]; ++f)
        back |= g.targets[f] == i && g.weights[f] == g.weights[e];
      CHECK(back);
      out.insert({std::min(i, j), std::max(i, j)});
    }
  return out;
}
}  // namespace

TEST_CASE("k-NN graph: k nearest others, symmetrised by union; components counted") {
  // Points on a line at 0, 1, 3, 10, 11: with k = 1 the edges are 0-1, 1-0, 2-1, 3-4, 4-3.
  Eigen::MatrixXd p(5, 1);
  p << 0, 1, 3, 10, 11;
  const NeighborGraph g = knn_graph(euclidean(p), 1);
  CHECK(g.edge_count() == 3);  // 0-1, 1-2, 3-4
  CHECK(edges(g) == std::set<std::pair<int, int>>{{0, 1}, {1, 2}, {3, 4}});
  CHECK(g.degree(1) == 2);
  std::vector<int> labels;
  CHECK(connected_components(g, &labels) == 2);
  CHECK(labels == std::vector<int>{0, 0, 0, 1, 1});
  CHECK(connected_components(knn_graph(euclidean(p), 3)) == 1);
  const NeighborGraph e = epsilon_graph(euclidean(p), 2.0);
  CHECK(e.edge_count() == 3);  // 0-1, 1-2 (2.0 <= eps), 3-4
  CHECK(edges(e) == std::set<std::pair<int, int>>{{0, 1}, {1, 2}, {3, 4}});
}

TEST_CASE("edge weights are the given distances") {
  Eigen::MatrixXd p(3, 2);
  p << 0, 0, 3, 0, 3, 4;                               // distances 3, 4 and 5
  const NeighborGraph g = knn_graph(euclidean(p), 2);  // complete
  CHECK(g.edge_count() == 3);
  for (int i = 0; i < 3; ++i)
    for (int e = g.offsets[i]; e < g.offsets[i + 1]; ++e) {
      const int j = g.targets[e];
      const double expected = (i + j == 1) ? 3.0 : (i + j == 3) ? 4.0 : 5.0;
      CHECK(g.weights[e] == expected);
    }
}

TEST_CASE("k-NN ties go to the lower index; k is clamped to [1, n - 1]") {
  // Node 1 sits at distance 1 from both 0 and 2: with k = 1 it keeps 0.
  Eigen::MatrixXd p(4, 1);
  p << 0, 1, 2, 7;
  const NeighborGraph g = knn_graph(euclidean(p), 1);
  // 0 -> 1, 1 -> 0 (tie with 2), 2 -> 1, 3 -> 2.
  CHECK(edges(g) == std::set<std::pair<int, int>>{{0, 1}, {1, 2}, {2, 3}});
  CHECK(knn_graph(euclidean(p), 0).edge_count() == g.edge_count());  // k = 0 acts as 1
  CHECK(knn_graph(euclidean(p), 99).edge_count() == 6);              // complete on 4 nodes
}

TEST_CASE("k-NN of 700 points on a coarse grid (many ties, threads) equals sorting each row") {
  // Integer coordinates: most distances tie, so the order of the offers matters.
  Eigen::MatrixXd p(700, 2);
  for (int i = 0; i < 700; ++i) p.row(i) << (i * 37) % 11, (i * 53) % 7;
  const Eigen::MatrixXd d = euclidean(p);
  for (int k : {1, 5, 12}) {
    CAPTURE(k);
    std::set<std::pair<int, int>> expected;
    for (int i = 0; i < 700; ++i) {
      std::vector<std::pair<double, int>> row;
      for (int j = 0; j < 700; ++j)
        if (j != i) row.push_back({d(i, j), j});
      std::sort(row.begin(), row.end());  // by distance, then the lower index
      for (int t = 0; t < k; ++t)
        expected.insert({std::min(i, row[t].second), std::max(i, row[t].second)});
    }
    CHECK(edges(knn_graph(d, k)) == expected);
  }
}

TEST_CASE("an epsilon graph joins exactly the pairs within epsilon") {
  Eigen::MatrixXd p(4, 2);
  p << 0, 0, 1, 0, 0, 1, 5, 5;  // 0-1 and 0-2 at 1, 1-2 at sqrt 2, 3 far
  CHECK(edges(epsilon_graph(euclidean(p), 1.0)) == std::set<std::pair<int, int>>{{0, 1}, {0, 2}});
  CHECK(edges(epsilon_graph(euclidean(p), 1.5)) ==
        std::set<std::pair<int, int>>{{0, 1}, {0, 2}, {1, 2}});
  std::vector<int> labels;
  CHECK(connected_components(epsilon_graph(euclidean(p), 1.5), &labels) == 2);
  CHECK(labels == std::vector<int>{0, 0, 0, 1});
  CHECK(epsilon_graph(euclidean(p), 0.5).edge_count() == 0);
  CHECK(connected_components(epsilon_graph(euclidean(p), 0.5)) == 4);
}

TEST_CASE("components are numbered in order of their lowest node") {
  Eigen::MatrixXd p(6, 1);
  p << 10, 0, 11, 1, 20, 21;  // {0, 2}, {1, 3}, {4, 5}
  std::vector<int> labels;
  CHECK(connected_components(knn_graph(euclidean(p), 1), &labels) == 3);
  CHECK(labels == std::vector<int>{0, 1, 0, 1, 2, 2});
}

TEST_CASE("default neighbour count follows round(sqrt(n)) clamped to [4, 12]") {
  CHECK(default_neighbor_count(3) == 2);
  CHECK(default_neighbor_count(10) == 4);
  CHECK(default_neighbor_count(35) == 6);
  CHECK(default_neighbor_count(100) == 10);
  CHECK(default_neighbor_count(2000) == 12);
}

TEST_CASE("graphs of one node have no edges") {
  const Eigen::MatrixXd d = Eigen::MatrixXd::Zero(1, 1);
  CHECK(knn_graph(d, 5).edge_count() == 0);
  CHECK(epsilon_graph(d, 1.0).edge_count() == 0);
  CHECK(connected_components(knn_graph(d, 5)) == 1);
}
