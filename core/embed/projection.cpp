#include "core/embed/projection.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <string>
#include <vector>

namespace manimo {

ProjectionModel make_projection_model(const IsomapResult& space) {
  ProjectionModel m;
  m.geodesic = space.geodesic;
  m.mean_sq_geodesic = space.geodesic.array().square().colwise().mean().transpose();
  const Eigen::Index dims = space.coords.cols();
  m.axis_weights = Eigen::MatrixXd::Zero(space.coords.rows(), dims);
  for (Eigen::Index k = 0; k < dims; ++k) {
    const double lambda =
        k < static_cast<Eigen::Index>(space.eigenvalues.size()) ? space.eigenvalues[k] : 0.0;
    if (lambda > 0) m.axis_weights.col(k) = space.coords.col(k) / lambda;
  }
  m.neighbors = space.neighbors_used;
  m.epsilon = space.epsilon_used;
  return m;
}

Result<ProjectedPoint> project_out_of_sample(const ProjectionModel& model,
                                             const Eigen::VectorXd& delta) {
  const int n = static_cast<int>(model.geodesic.rows());
  if (delta.size() != n)
    return Error{"projection: got " + std::to_string(delta.size()) + " distances for a space of " +
                 std::to_string(n) + " samples"};
  if (n == 0) return Error{"projection: the space has no samples"};
  for (int i = 0; i < n; ++i)
    if (!std::isfinite(delta[i]) || delta[i] < 0)
      return Error{"projection: distance to sample " + std::to_string(i) +
                   " is not a finite distance"};

  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  auto closer = [&](int a, int b) {
    return delta[a] < delta[b] || (delta[a] == delta[b] && a < b);
  };
  std::vector<int> via;
  if (model.epsilon > 0) {
    for (int i = 0; i < n; ++i)
      if (delta[i] <= model.epsilon) via.push_back(i);
    if (via.empty()) via.push_back(*std::min_element(order.begin(), order.end(), closer));
  } else {
    const int k = std::clamp(model.neighbors, 1, n);
    std::partial_sort(order.begin(), order.begin() + k, order.end(), closer);
    via.assign(order.begin(), order.begin() + k);
  }

  Eigen::VectorXd g = Eigen::VectorXd::Constant(n, std::numeric_limits<double>::infinity());
  for (int i : via) g = g.cwiseMin((model.geodesic.col(i).array() + delta[i]).matrix());

  ProjectedPoint p;
  const Eigen::VectorXd centred = g.array().square().matrix() - model.mean_sq_geodesic;
  p.coords = -0.5 * model.axis_weights.transpose() * centred;
  p.nearest = *std::min_element(order.begin(), order.end(), closer);
  p.nearest_distance = delta[p.nearest];
  return p;
}

}  // namespace manimo
