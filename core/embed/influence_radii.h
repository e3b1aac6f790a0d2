// The semantic-space plot's "region of influence" of each sample: half the distance to its
// nearest other sample, so discs of that radius never overlap. Computed through the k-d tree
// of core/embed/nearest_neighbors.h (the O(n^2) scan it replaces stalled the editor for seconds
// when a 10,000-sample space opened), with the same numbers as that scan.
#pragma once
#include <Eigen/Core>
#include <vector>

namespace manimo {

// One entry per row of `points` (rows are points, any dimension): half the distance to the
// nearest other row. 0 for a lone point, for a point with an exact duplicate, and for a
// point with a non-finite coordinate (such points are also nobody's neighbour).
std::vector<double> influence_radii(const Eigen::MatrixXd& points);

}  // namespace manimo
