// Distance from each point to its nearest other point, through a nanoflann k-d tree (the
// brute-force O(n^2) scan was the cost of every build and every space load).
#pragma once
#include <Eigen/Core>
#include <vector>

namespace manimo {

// One entry per row of `points` (rows are points); empty for fewer than 2 points.
std::vector<double> nearest_neighbor_distances(const Eigen::MatrixXd& points);

}  // namespace manimo
