// Landmark ISOMAP (de Silva & Tenenbaum 2003, "Global versus local methods in nonlinear
// dimensionality reduction"): geodesics from M landmarks only (M Dijkstra runs instead of n),
// classical MDS of the M x M landmark geodesics, then every point placed by distance-based
// triangulation from its squared geodesics to the landmarks. Cost O(M n log n + M^2 n)
// instead of O(n^2 log n), memory M x n instead of n x n.
#pragma once
#include <Eigen/Core>
#include <vector>

#include "core/base/result.h"
#include "core/embed/neighbor_graph.h"

namespace manimo {

// Valid when coords is n x dims, landmarks holds M distinct node indices and
// landmark_geodesic is M x n (row m: geodesic distances from landmarks[m]).
struct LandmarkIsomapResult {
  Eigen::MatrixXd coords;             // n x dims, centred, axes along the principal directions
  std::vector<int> landmarks;         // chosen by MaxMin: each the farthest from those before
  Eigen::MatrixXd landmark_geodesic;  // M x n
  Eigen::VectorXd eigenvalues;  // the top `dims` of the landmarks' centred Gram matrix, descending
  double geodesic_s = 0, mds_s = 0;  // wall seconds of the two stages
};

// `graph` must be connected. M is clamped to [dims + 1, n]. The first landmark is node 0.
// Errors: a disconnected graph, n < dims + 1, or fewer positive landmark eigenvalues than dims.
Result<LandmarkIsomapResult> landmark_isomap(const NeighborGraph& graph, int landmark_count,
                                             int dims);

}  // namespace manimo
