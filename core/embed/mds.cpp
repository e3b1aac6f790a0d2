#include "core/embed/mds.h"

#include <Spectra/SymEigsSolver.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "core/base/huge_pages.h"
#include "core/base/parallel_for.h"
#include "core/embed/simd_kernels.h"

namespace manimo {

namespace {
constexpr int kThreadedProductFrom = 512;  // points; below, one thread does both halves
}  // namespace

Eigen::MatrixXd double_centred_gram(const Eigen::MatrixXd& distances) {
  Eigen::MatrixXd b(distances.rows(), distances.cols());
  advise_huge_pages(b.data(), sizeof(double) * b.size());
  b = distances.array().square().matrix();
  const Eigen::RowVectorXd col_mean = b.colwise().mean();  // = row means (symmetric)
  const double all_mean = col_mean.mean();
  b.rowwise() -= col_mean;
  b.colwise() -= col_mean.transpose();
  b.array() = -0.5 * (b.array() + all_mean);
  return b;
}

namespace {

// Products with B = -1/2 J A J, A = D∘D, without forming A or B: each product reads the lower
// triangle of D once (half the memory traffic of a stored B), squaring on the fly. The
// columns are split in kPieces fixed pieces of equal work, handed to the threads as they come
// free (a thread the machine has descheduled holds up at most one piece), whose partial sums
// are added in a fixed order, so the result does not depend on the threads.
struct CentredGramProduct {
  using Scalar = double;
  static constexpr int kPieces = 8;
  const Eigen::MatrixXd& d;
  double shift = 0.0;               // the solver sees B + shift I
  int bounds[kPieces + 1] = {};     // piece k is columns [bounds[k], bounds[k + 1])
  mutable Eigen::MatrixXd partial;  // n x kPieces; piece k writes rows >= bounds[k] only
  mutable Eigen::VectorXd centred;

  explicit CentredGramProduct(const Eigen::MatrixXd& distances) : d(distances) {
    const Eigen::Index n = d.rows();
    // Column j of the lower triangle has n - 1 - j entries: columns [0, j) hold a share
    // 1 - (1 - j / n)^2 of the triangle's area, so equal shares start at n (1 - sqrt(1 - k / K)).
    for (int k = 0; k <= kPieces; ++k)
      bounds[k] = static_cast<int>(std::lround(
          static_cast<double>(n) * (1.0 - std::sqrt(1.0 - static_cast<double>(k) / kPieces))));
    partial.resize(n, kPieces);
    centred.resize(n);
  }
  Eigen::Index rows() const { return d.rows(); }
  Eigen::Index cols() const { return d.cols(); }
  // Threads only when a product is worth a thread start (about 50 us here): at n = 35 the 33
  // products' thread starts made ISOMAP 20 times slower than its arithmetic. The pieces and
  // their sum are the same either way, so the result does not change.
  int threads() const { return d.rows() >= kThreadedProductFrom ? default_thread_count() : 1; }

  // y = A x (A symmetric, from the lower triangle of D).
  void squared_product(const double* x_in, double* y_out) const {
    const int n = static_cast<int>(d.rows());
    parallel_for(
        kPieces,
        [&](int k) {
          double* y = partial.col(k).data();
          std::fill(y + bounds[k], y + n, 0.0);
          for (int j = bounds[k]; j < bounds[k + 1]; ++j)
            y[j] += squared_column_product(d.col(j).data() + j + 1, x_in + j + 1, y + j + 1,
                                           n - 1 - j, x_in[j]);
        },
        threads());
    Eigen::Map<Eigen::VectorXd> y(y_out, n);
    y = partial.col(0);
    for (int k = 1; k < kPieces; ++k) y.tail(n - bounds[k]) += partial.col(k).tail(n - bounds[k]);
  }

  // Y = A X for all columns of X in one pass over the lower triangle (the final check of
  // the eigenpairs: one read of D instead of one per pair). The same pieces as above.
  void squared_block_product(const Eigen::MatrixXd& x, Eigen::MatrixXd& y) const {
    const int n = static_cast<int>(d.rows());
    Eigen::MatrixXd part[kPieces];
    parallel_for(
        kPieces,
        [&](int k) {
          Eigen::MatrixXd& p = part[k];
          p.setZero(n, x.cols());
          Eigen::VectorXd a(n);
          for (int j = bounds[k]; j < bounds[k + 1]; ++j) {
            const int m = n - 1 - j;
            auto c = a.head(m);
            c = d.col(j).tail(m).array().square().matrix();
            p.bottomRows(m).noalias() += c * x.row(j);
            p.row(j).noalias() += c.transpose() * x.bottomRows(m);
          }
        },
        threads());
    y = part[0];
    for (int k = 1; k < kPieces; ++k) y += part[k];
  }

  // B X, column by column as perform_op with shift 0.
  Eigen::MatrixXd centred_block_product(const Eigen::MatrixXd& x) const {
    const Eigen::MatrixXd c = x.rowwise() - x.colwise().mean();
    Eigen::MatrixXd y;
    squared_block_product(c, y);
    return -0.5 * (y.rowwise() - y.colwise().mean());
  }

  void perform_op(const double* x_in, double* y_out) const {
    const Eigen::Index n = d.rows();
    Eigen::Map<const Eigen::VectorXd> x(x_in, n);
    Eigen::Map<Eigen::VectorXd> y(y_out, n);
    centred = x.array() - x.mean();
    squared_product(centred.data(), y_out);
    y = -0.5 * (y.array() - y.mean()).matrix() + shift * x;
  }
};

// |B|_F from A = D∘D without forming B: |JAJ|_F^2 = |A|_F^2 - 2 n |r|^2 + n^2 m^2, with r the
// row means of A and m their mean. Only the solver's shift uses it.
double centred_gram_norm(const Eigen::MatrixXd& d) {
  const Eigen::Index n = d.rows();
  Eigen::VectorXd r = Eigen::VectorXd::Zero(n);
  double a2 = 0;
  for (Eigen::Index j = 0; j < n; ++j) {
    const auto sq = d.col(j).array().square();
    r[j] = sq.sum();
    a2 += sq.square().sum();
  }
  r /= static_cast<double>(n);
  const double m = r.mean();
  const double nn = static_cast<double>(n);
  return 0.5 * std::sqrt(std::max(0.0, a2 - 2 * nn * r.squaredNorm() + nn * nn * m * m));
}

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
  const double b_norm = centred_gram_norm(distances);
  if (!(b_norm > 0)) return Error{"classical MDS: all distances are zero"};

  // Spectra 1.0.1's implicitly restarted Lanczos returns garbage (while reporting success)
  // when B has exact zero eigenvalues beyond the Krylov space, e.g. points exactly in a plane.
  // B and B + shift * I have the same eigenvectors; with shift = |B|_F no eigenvalue of the
  // shifted matrix is zero (trace B >= 0 rules out lambda = -|B|_F), and the order is kept.
  // Spectra: nev < ncv <= n. A Krylov space of 6 nev vectors converges before the first
  // restart: for 5 pairs, 31 products on swiss rolls of 500 to 4000 points (k = 6 to 12), a
  // noisy roll and an S-curve, against 33 to 36 with 20 vectors (one or two restarts).
  const int ncv = std::min(n, std::max(6 * nev, 20));
  CentredGramProduct op(distances);
  op.shift = b_norm;
  Spectra::SymEigsSolver<CentredGramProduct> eigs(op, nev, ncv);
  eigs.init();
  eigs.compute(Spectra::SortRule::LargestAlge, 10000, 1e-11);
  const Eigen::MatrixXd v = eigs.eigenvectors();
  const Eigen::VectorXd lambda = eigs.eigenvalues().array() - b_norm;
  // Never trust a result blindly: the pairs must be orthonormal and satisfy B v = lambda v.
  double residual = 0;
  if (v.cols() == nev) residual = (op.centred_block_product(v) - v * lambda.asDiagonal()).norm();
  const double ortho =
      v.cols() == nev ? (v.transpose() * v - Eigen::MatrixXd::Identity(nev, nev)).norm() : 1.0;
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
