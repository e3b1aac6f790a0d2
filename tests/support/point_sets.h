// Test helpers: small point sets with known geometry and their exact distance matrices.
#pragma once
#include <Eigen/Core>
#include <random>

namespace manimo::test {

// Euclidean distances between the rows of `pts`, computed directly (no Gram shortcut).
inline Eigen::MatrixXd euclidean(const Eigen::MatrixXd& pts) {
  const Eigen::Index n = pts.rows();
  Eigen::MatrixXd d(n, n);
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < n; ++j) d(i, j) = (pts.row(i) - pts.row(j)).norm();
  return d;
}

// n points uniform in [-1, 1]^dims, reproducible from the seed.
inline Eigen::MatrixXd random_points(int n, int dims, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  Eigen::MatrixXd p(n, dims);
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < dims; ++k) p(i, k) = u(rng);
  return p;
}

}  // namespace manimo::test
