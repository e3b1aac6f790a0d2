#include "core/embed/influence_radii.h"

#include <cmath>

#include "core/embed/nearest_neighbors.h"

namespace manimo {

std::vector<double> influence_radii(const Eigen::MatrixXd& points) {
  const Eigen::Index n = points.rows();
  std::vector<double> out(static_cast<size_t>(n), 0.0);
  // Non-finite points stay out of the tree: in the pairwise scan every distance to them is
  // NaN or infinite, so they never were anyone's nearest neighbour.
  std::vector<Eigen::Index> finite_rows;
  finite_rows.reserve(static_cast<size_t>(n));
  for (Eigen::Index i = 0; i < n; ++i)
    if (points.row(i).allFinite()) finite_rows.push_back(i);
  if (finite_rows.size() < 2) return out;
  Eigen::MatrixXd finite(static_cast<Eigen::Index>(finite_rows.size()), points.cols());
  for (size_t k = 0; k < finite_rows.size(); ++k)
    finite.row(static_cast<Eigen::Index>(k)) = points.row(finite_rows[k]);
  const std::vector<double> nearest = nearest_neighbor_distances(finite);
  for (size_t k = 0; k < finite_rows.size(); ++k)
    out[static_cast<size_t>(finite_rows[k])] = std::isfinite(nearest[k]) ? 0.5 * nearest[k] : 0.0;
  return out;
}

}  // namespace manimo
