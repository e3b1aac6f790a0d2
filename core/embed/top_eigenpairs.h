// The top eigenpairs of a dense symmetric matrix, when only a few of many are needed (the
// landmarks' Gram matrix of landmark ISOMAP, the subsample Gram of projected_neighbors):
// Spectra's Lanczos on b + |b|_F I (the shift keeps Spectra 1.0.1 away from exact zero
// eigenvalues, as in mds.cpp), its pairs checked (|b v - lambda v| <= 1e-8 |b|_F,
// orthonormal); Eigen's dense solver for under 100 rows or when that check fails.
#pragma once
#include <Eigen/Core>

namespace manimo {

// values: the top min(count, rows) eigenvalues, descending; vectors: theirs, by column.
// False only when the dense solver fails too.
bool top_eigenpairs(const Eigen::MatrixXd& b, int count, Eigen::VectorXd& values,
                    Eigen::MatrixXd& vectors);

}  // namespace manimo
