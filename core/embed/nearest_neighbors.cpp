#include "core/embed/nearest_neighbors.h"

#include <cmath>
#include <nanoflann.hpp>

namespace manimo {

std::vector<double> nearest_neighbor_distances(const Eigen::MatrixXd& points) {
  const Eigen::Index n = points.rows();
  if (n < 2) return {};
  using Tree = nanoflann::KDTreeEigenMatrixAdaptor<Eigen::MatrixXd>;
  const Tree tree(static_cast<size_t>(points.cols()), std::cref(points), 10);
  std::vector<double> out(static_cast<size_t>(n));
  Eigen::VectorXd query(points.cols());
  Eigen::Index index[2];
  double dist_sq[2];
  for (Eigen::Index i = 0; i < n; ++i) {
    query = points.row(i).transpose();
    // The first hit is the point itself (or an exact duplicate, at distance 0 too).
    tree.query(query.data(), 2, index, dist_sq);
    out[static_cast<size_t>(i)] = std::sqrt(dist_sq[1]);
  }
  return out;
}

}  // namespace manimo
