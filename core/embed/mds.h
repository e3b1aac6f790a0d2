// Classical (Torgerson) multidimensional scaling: points whose Euclidean distances best
// match given distances. B = -1/2 J D^2 J (D^2 the element-wise squared distances, J the
// centring matrix); coordinates are the top eigenvectors of B scaled by the square roots of
// their eigenvalues. Only the top eigenpairs are computed (Spectra's Lanczos solver, on
// B + |B|_F I: Spectra 1.0.1 silently returns garbage for matrices with exact zero
// eigenvalues, such as points lying exactly in a plane; the shift keeps the eigenvectors and
// the order). Every result is checked (orthonormal, |B v - lambda v| small) before use.
#pragma once
#include <Eigen/Core>

#include "core/base/result.h"

namespace manimo {

// Valid when coords is n x dims, eigenvalues (descending) has `eigenpairs` >= dims entries
// and eigenvectors is n x eigenpairs with unit, mutually orthogonal columns.
struct MdsResult {
  Eigen::MatrixXd coords;        // n x dims: column k = sqrt(max(lambda_k, 0)) * v_k
  Eigen::VectorXd eigenvalues;   // the top (largest algebraic) eigenvalues of B, descending
  Eigen::MatrixXd eigenvectors;  // n x eigenpairs; each column's largest-magnitude entry > 0
};

// `distances`: n x n symmetric, finite. Computes max(dims, eigenpairs) eigenpairs, at most
// n - 1 (Spectra needs fewer eigenpairs than rows); errors when n - 1 < dims. Eigenvalues
// <= 0 (non-Euclidean distances, or data of lower dimension) give zero coordinates, never NaN.
Result<MdsResult> classical_mds(const Eigen::MatrixXd& distances, int dims, int eigenpairs = 0);

// The double-centred matrix B = -1/2 J D^2 J of classical MDS.
Eigen::MatrixXd double_centred_gram(const Eigen::MatrixXd& distances);

}  // namespace manimo
