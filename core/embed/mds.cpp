#include "core/embed/mds.h"

#include <Spectra/SymEigsSolver.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace manimo {

Eigen::MatrixXd double_centred_gram(const Eigen::MatrixXd& distances) {
  Eigen::MatrixXd b = distances.array().square().matrix();
  const Eigen::RowVectorXd col_mean = b.colwise().mean();  // = row means (symmetric)
  const double all_mean = col_mean.mean();
  b.rowwise() -= col_mean;
  b.colwise() -= col_mean.transpose();
  b.array() = -0.5 * (b.array() + all_mean);
  return b;
}

namespace {
// y = (B + shift I) x for Spectra, without storing the shifted matrix.
struct ShiftedProduct {
  using Scalar = double;
  const Eigen::MatrixXd& b;
  double shift;
  Eigen::Index rows() const { return b.rows(); }
  Eigen::Index cols() const { return b.cols(); }
  void perform_op(const double* x_in, double* y_out) const {
    Eigen::Map<const Eigen::VectorXd> x(x_in, b.cols());
    Eigen::Map<Eigen::VectorXd> y(y_out, b.rows());
    y.noalias() = b * x;
    y += shift * x;
  }
};
}  // namespace

Result<MdsResult> classical_mds(const Eigen::MatrixXd& distances, int dims, int eigenpairs) {
  const int n = static_cast<int>(distances.rows());
  if (distances.cols() != n) return Error{"classical MDS needs a square distance matrix"};
  if (dims < 1)
    return Error{"classical MDS needs at least 1 dimension, got " + std::to_string(dims)};
  if (n - 1 < dims)
    return Error{"classical MDS in " + std::to_string(dims) + " dimensions needs at least " +
                 std::to_string(dims + 1) + " points, got " + std::to_string(n)};
  const int nev = std::min(std::max(dims, eigenpairs), n - 1);
  const Eigen::MatrixXd b = double_centred_gram(distances);
  const double b_norm = b.norm();
  if (!(b_norm > 0)) return Error{"classical MDS: all distances are zero"};

  // Spectra 1.0.1's implicitly restarted Lanczos returns garbage (while reporting success)
  // when B has exact zero eigenvalues beyond the Krylov space, e.g. points exactly in a plane.
  // B and B + shift * I have the same eigenvectors; with shift = |B|_F no eigenvalue of the
  // shifted matrix is zero (trace B >= 0 rules out lambda = -|B|_F), and the order is kept.
  // Spectra: nev < ncv <= n. A generous Krylov space converges in few restarts.
  const int ncv = std::min(n, std::max(2 * nev + 1, 20));
  ShiftedProduct op{b, b_norm};
  Spectra::SymEigsSolver<ShiftedProduct> eigs(op, nev, ncv);
  eigs.init();
  eigs.compute(Spectra::SortRule::LargestAlge, 10000, 1e-11);
  const Eigen::MatrixXd v = eigs.eigenvectors();
  const Eigen::VectorXd lambda = eigs.eigenvalues().array() - b_norm;
  // Never trust a result blindly: the pairs must be orthonormal and satisfy B v = lambda v.
  const double residual = (b * v - v * lambda.asDiagonal()).norm();
  const double ortho = (v.transpose() * v - Eigen::MatrixXd::Identity(nev, nev)).norm();
  if (eigs.info() != Spectra::CompInfo::Successful || v.cols() != nev ||
      !(residual <= 1e-8 * b_norm) || !(ortho <= 1e-8))
    return Error{"classical MDS: the eigen-solver did not converge for " + std::to_string(n) +
                 " points"};

  MdsResult r;
  r.eigenvalues = lambda;  // descending for LargestAlge
  r.eigenvectors = v;
  for (int k = 0; k < nev; ++k) {
    // Deterministic sign (scikit-learn's svd_flip rule): largest-magnitude entry positive.
    Eigen::Index at = 0;
    r.eigenvectors.col(k).cwiseAbs().maxCoeff(&at);
    if (r.eigenvectors(at, k) < 0) r.eigenvectors.col(k) *= -1.0;
  }
  r.coords.resize(n, dims);
  for (int k = 0; k < dims; ++k)
    r.coords.col(k) = std::sqrt(std::max(r.eigenvalues[k], 0.0)) * r.eigenvectors.col(k);
  return r;
}

}  // namespace manimo
