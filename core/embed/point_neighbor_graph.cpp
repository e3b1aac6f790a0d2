#include <algorithm>
#include <cmath>
#include <nanoflann.hpp>
#include <utility>
#include <vector>

#include "core/embed/neighbor_graph.h"

namespace manimo {

NeighborGraph knn_graph_of_points(const Eigen::MatrixXd& points, int k) {
  const int n = static_cast<int>(points.rows());
  k = std::min(std::max(k, 1), n - 1);
  NeighborGraph g;
  g.node_count = n;
  g.offsets.assign(1, 0);
  if (n == 0) return g;
  std::vector<std::vector<int>> adj(n);
  if (k > 0) {
    using Tree = nanoflann::KDTreeEigenMatrixAdaptor<Eigen::MatrixXd>;
    const Tree tree(static_cast<size_t>(points.cols()), std::cref(points), 10);
    std::vector<Eigen::Index> index(k + 1);
    std::vector<double> dist_sq(k + 1);
    Eigen::VectorXd query(points.cols());
    for (int i = 0; i < n; ++i) {
      query = points.row(i).transpose();
      nanoflann::KNNResultSet<double, Eigen::Index> hits(static_cast<size_t>(k + 1));
      hits.init(index.data(), dist_sq.data());
      tree.index->findNeighbors(hits, query.data(), nanoflann::SearchParams());
      const size_t found = hits.size();
      int taken = 0;
      for (size_t h = 0; h < found && taken < k; ++h) {
        const int j = static_cast<int>(index[h]);
        if (j == i) continue;  // the point itself (an exact duplicate may come first)
        adj[i].push_back(j);
        adj[j].push_back(i);
        ++taken;
      }
    }
  }
  for (int i = 0; i < n; ++i) {
    auto& a = adj[i];
    std::sort(a.begin(), a.end());
    a.erase(std::unique(a.begin(), a.end()), a.end());
    for (int j : a) {
      g.targets.push_back(j);
      // Computed from the lower index, so both directions carry the very same number.
      const int lo = std::min(i, j), hi = std::max(i, j);
      g.weights.push_back((points.row(lo) - points.row(hi)).norm());
    }
    g.offsets.push_back(static_cast<int>(g.targets.size()));
  }
  return g;
}

}  // namespace manimo
