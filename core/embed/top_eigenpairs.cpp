#include "core/embed/top_eigenpairs.h"

#include <Spectra/MatOp/DenseSymMatProd.h>
#include <Spectra/SymEigsSolver.h>

#include <Eigen/Eigenvalues>
#include <algorithm>

namespace manimo {

bool top_eigenpairs(const Eigen::MatrixXd& b, int count, Eigen::VectorXd& values,
                    Eigen::MatrixXd& vectors) {
  const int m = static_cast<int>(b.rows());
  constexpr int kLanczosFrom = 100;  // rows; the dense solve of 300 took 50-80 ms here
  if (m >= kLanczosFrom && count < m) {
    const double norm = b.norm();
    const Eigen::MatrixXd shifted = b + norm * Eigen::MatrixXd::Identity(m, m);
    Spectra::DenseSymMatProd<double> op(shifted);
    Spectra::SymEigsSolver<Spectra::DenseSymMatProd<double>> eigs(
        op, count, std::min(m, std::max(2 * count + 1, 20)));
    eigs.init();
    eigs.compute(Spectra::SortRule::LargestAlge, 10000, 1e-11);
    if (eigs.info() == Spectra::CompInfo::Successful && eigs.eigenvectors().cols() == count) {
      values = eigs.eigenvalues().array() - norm;
      vectors = eigs.eigenvectors();
      const double residual = (b * vectors - vectors * values.asDiagonal()).norm();
      const double ortho =
          (vectors.transpose() * vectors - Eigen::MatrixXd::Identity(count, count)).norm();
      if (residual <= 1e-8 * norm && ortho <= 1e-8) return true;
    }
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(b);
  if (eig.info() != Eigen::Success) return false;
  const int k = std::min(count, m);
  values = eig.eigenvalues().reverse().head(k);
  vectors = eig.eigenvectors().rowwise().reverse().leftCols(k);
  return true;
}

}  // namespace manimo
