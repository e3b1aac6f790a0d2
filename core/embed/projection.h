// Out-of-sample projection: places a new clip in an existing ISOMAP space without
// re-embedding (landmark MDS / Nystrom extension; de Silva & Tenenbaum 2004, and
// scikit-learn's Isomap.transform). The clip's geodesic distance to sample t goes through
// its graph neighbours among the samples:
//
//   g_t = min over the clip's k nearest samples i (or, for an epsilon space, the samples
//         within epsilon; the nearest one if none is) of  delta_i + G(i, t)
//
// with delta the clip's feature distances to the samples and G the space's geodesics. Then
// coordinate k is   y_k = -1/2 * sum_t v_k(t) (g_t^2 - mu_t) / sqrt(lambda_k),
// mu_t the mean of column t of G^2 and (lambda_k, v_k) the MDS eigenpairs. A sample
// projected with its own distances lands exactly on its coordinates.
#pragma once
#include <Eigen/Core>

#include "core/base/result.h"
#include "core/embed/isomap.h"

namespace manimo {

// What projection needs of a space, precomputed once. Valid when built by
// make_projection_model() from a valid IsomapResult.
struct ProjectionModel {
  Eigen::MatrixXd geodesic;          // n x n, the space's geodesics
  Eigen::VectorXd mean_sq_geodesic;  // mu: column means of geodesic^2
  Eigen::MatrixXd axis_weights;  // n x dims: v_k / sqrt(lambda_k) (= coords_k / lambda_k); 0 where
                                 // lambda_k <= 0
  int neighbors = 0;             // k of the space's graph (0: epsilon graph)
  double epsilon = 0.0;
};

ProjectionModel make_projection_model(const IsomapResult& space);

struct ProjectedPoint {
  Eigen::VectorXd coords;       // dims
  int nearest = -1;             // the sample nearest in feature distance
  double nearest_distance = 0;  // its feature distance
};

// `feature_distances`: the clip's feature distances to the n samples (all finite, >= 0).
Result<ProjectedPoint> project_out_of_sample(const ProjectionModel& model,
                                             const Eigen::VectorXd& feature_distances);

}  // namespace manimo
