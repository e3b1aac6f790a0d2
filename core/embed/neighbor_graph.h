// The neighbour graph of ISOMAP (Tenenbaum et al. 2000): nodes are samples, edges join
// near samples and weigh their feature distance. Always undirected: an edge i-j exists
// when j is among i's k nearest OR i among j's (the k-NN graph), or when d(i, j) <= epsilon
// (the epsilon ball). This is scikit-learn's convention (k neighbours not counting the
// sample itself, symmetrised by union).
#pragma once
#include <Eigen/Core>
#include <algorithm>
#include <vector>

namespace manimo {

// Compressed adjacency lists. Valid when offsets has node_count + 1 entries, starts at 0,
// is non-decreasing and ends at targets.size() == weights.size(); every edge is stored in
// both directions with the same weight.
struct NeighborGraph {
  int node_count = 0;
  std::vector<int> offsets;     // node i's edges are [offsets[i], offsets[i + 1])
  std::vector<int> targets;     // neighbour index
  std::vector<double> weights;  // feature distance to it

  int degree(int i) const { return offsets[i + 1] - offsets[i]; }
  int edge_count() const { return static_cast<int>(targets.size()) / 2; }
};

// The graph of per-node neighbour lists, symmetrised by union (each edge stored both ways,
// sorted, without repeats). `weight(lo, hi)`, lo < hi, gives an edge's weight: computed
// from the lower index, so both directions carry the very same number.
template <class WeightFn>
NeighborGraph graph_from_lists(const std::vector<std::vector<int>>& lists, WeightFn weight) {
  const int n = static_cast<int>(lists.size());
  std::vector<std::vector<int>> adj(n);
  for (int i = 0; i < n; ++i)
    for (int j : lists[i]) {
      adj[i].push_back(j);
      adj[j].push_back(i);
    }
  NeighborGraph g;
  g.node_count = n;
  g.offsets.assign(1, 0);
  for (int i = 0; i < n; ++i) {
    std::vector<int>& a = adj[i];
    std::sort(a.begin(), a.end());
    a.erase(std::unique(a.begin(), a.end()), a.end());
    for (int j : a) {
      g.targets.push_back(j);
      g.weights.push_back(weight(std::min(i, j), std::max(i, j)));
    }
    g.offsets.push_back(static_cast<int>(g.targets.size()));
  }
  return g;
}

// `distances`: n x n symmetric. k is clamped to [1, n - 1]. Ties in distance go to the
// lower index.
NeighborGraph knn_graph(const Eigen::MatrixXd& distances, int k);
NeighborGraph epsilon_graph(const Eigen::MatrixXd& distances, double epsilon);

// The k-NN graph of points (rows) under Euclidean distance, through a nanoflann k-d tree, for
// sets too large for a distance matrix (core/embed/point_neighbor_graph.cpp). The same graph
// as knn_graph(pairwise Euclidean distances, k) except that exact distance ties may be broken
// differently.
NeighborGraph knn_graph_of_points(const Eigen::MatrixXd& points, int k);

// Number of connected components; `labels` (optional) gets each node's component, numbered
// in order of the components' lowest node.
int connected_components(const NeighborGraph& graph, std::vector<int>* labels = nullptr);

// The k used when none is given, for n samples: round(sqrt(n)) clamped to [4, 12], and to
// n - 1. Small sets (35 clips: k = 6) get about one style group's worth of neighbours plus
// one; large dense sets (2000 samples: k = 12) stay local and cheap.
int default_neighbor_count(int n);

}  // namespace manimo
