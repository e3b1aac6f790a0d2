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
  std::vector<std::vector<int>> lists(n);
  if (n > 0 && k > 0) {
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
        lists[i].push_back(j);
        ++taken;
      }
    }
  }
  return graph_from_lists(
      lists, [&points](int lo, int hi) { return (points.row(lo) - points.row(hi)).norm(); });
}

}  // namespace manimo
