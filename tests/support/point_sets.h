// Test helpers: small point sets with known geometry and their exact distance matrices.
#pragma once
#include <Eigen/Core>
#include <cmath>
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

// n points on the swiss roll (the ISOMAP paper's test manifold, scikit-learn's
// make_swiss_roll without noise): angle t in [1.5 pi, 4.5 pi], height in [0, 20].
inline Eigen::MatrixXd swiss_roll(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> ut(1.5 * M_PI, 4.5 * M_PI), uh(0, 20);
  Eigen::MatrixXd p(n, 3);
  for (int i = 0; i < n; ++i) {
    const double t = ut(rng);
    p.row(i) << t * std::cos(t), uh(rng), t * std::sin(t);
  }
  return p;
}

}  // namespace manimo::test
