// Test helper: relative Procrustes error between two point sets (rows = points) after
// centring both and the best rotation/reflection of `b` onto `a` (no scaling):
// |A - B R|_F / |A|_F.
#pragma once
#include <Eigen/Dense>

namespace manimo::test {

inline double procrustes_error(const Eigen::MatrixXd& a_in, const Eigen::MatrixXd& b_in) {
  const Eigen::MatrixXd a = a_in.rowwise() - a_in.colwise().mean();
  const Eigen::MatrixXd b = b_in.rowwise() - b_in.colwise().mean();
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(b.transpose() * a,
                                        Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Eigen::MatrixXd r = svd.matrixU() * svd.matrixV().transpose();
  return (a - b * r).norm() / a.norm();
}

}  // namespace manimo::test
