#include "core/embed/neighbor_graph.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <utility>

namespace manimo {

namespace {
NeighborGraph from_lists(const Eigen::MatrixXd& distances,
                         const std::vector<std::vector<int>>& lists) {
  return graph_from_lists(lists, [&distances](int lo, int hi) { return distances(lo, hi); });
}
}  // namespace

NeighborGraph knn_graph(const Eigen::MatrixXd& distances, int k) {
  const int n = static_cast<int>(distances.rows());
  k = std::min(std::max(k, 1), n - 1);  // 0 for a single node: no edges
  std::vector<std::vector<int>> lists(n);
  // The k nearest of each node in one pass over its column (= its row: the matrix is
  // symmetric, and a column is contiguous). `best` stays sorted by (distance, index); a later
  // index never displaces an equal distance, so ties go to the lower index.
  std::vector<std::pair<double, int>> best;
  for (int i = 0; i < n && k > 0; ++i) {
    const double* col = distances.col(i).data();
    best.clear();
    for (int j = 0; j < n; ++j) {
      if (j == i) continue;
      const double dj = col[j];
      if (static_cast<int>(best.size()) == k) {
        if (!(dj < best.back().first)) continue;
        best.pop_back();
      }
      auto at = std::upper_bound(best.begin(), best.end(), std::make_pair(dj, j));
      best.insert(at, {dj, j});
    }
    for (const auto& b : best) lists[i].push_back(b.second);
  }
  return from_lists(distances, lists);
}

NeighborGraph epsilon_graph(const Eigen::MatrixXd& distances, double epsilon) {
  const int n = static_cast<int>(distances.rows());
  std::vector<std::vector<int>> lists(n);
  for (int j = 0; j < n; ++j) {  // column by column: contiguous reads
    const double* col = distances.col(j).data();
    for (int i = 0; i < j; ++i)
      if (col[i] <= epsilon) lists[i].push_back(j);
  }
  return from_lists(distances, lists);
}

int connected_components(const NeighborGraph& graph, std::vector<int>* labels) {
  const int n = graph.node_count;
  std::vector<int> label(n, -1), stack;
  int count = 0;
  for (int s = 0; s < n; ++s) {
    if (label[s] >= 0) continue;
    label[s] = count;
    stack.assign(1, s);
    while (!stack.empty()) {
      const int u = stack.back();
      stack.pop_back();
      for (int e = graph.offsets[u]; e < graph.offsets[u + 1]; ++e) {
        const int v = graph.targets[e];
        if (label[v] < 0) {
          label[v] = count;
          stack.push_back(v);
        }
      }
    }
    ++count;
  }
  if (labels) *labels = std::move(label);
  return count;
}

int default_neighbor_count(int n) {
  const int k = std::clamp(static_cast<int>(std::lround(std::sqrt(static_cast<double>(n)))), 4, 12);
  return std::max(1, std::min(k, n - 1));
}

}  // namespace manimo
