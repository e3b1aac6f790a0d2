// Exact neighbour lists of many long rows without all n^2 distances. An orthonormal
// projection never lengthens a distance, so with the rows projected on a few principal
// directions (a KD-tree over them) a row's true k nearest rows are all within tau in the
// projection, tau the k-th smallest true distance among its k nearest in the projection;
// only those candidates get a full distance. The dense samples of a space are blends of a few
// clips and lie close to a low-dimensional subspace, so the candidates are few more than k:
// the 10,000-sample k-NN lists took 10 s of Gram products and now take a fraction of that.
// The answer is the same as the all-pairs one (ties: the lower index), only faster; when the
// rows are not close to a subspace, `projected_neighbors_plan` says so and callers keep the
// all-pairs form.
#pragma once
#include <Eigen/Core>
#include <vector>

#include "core/base/progress.h"

namespace manimo {

// The principal directions of the rows (columns, orthonormal) and the projected rows.
struct RowProjection {
  // The rows as columns (D x n), for direct distances: a column-major n x D matrix strides a
  // row by n, a cache miss per element. Kept even when no projection pays.
  Eigen::MatrixXd by_column;
  Eigen::MatrixXd basis;      // D x r; no columns when a projection would not pay
  Eigen::MatrixXd projected;  // n x r: (row - mean) * basis
  double kept_variance = 0;   // share of the sampled rows' variance the basis keeps
};

// False when a projection cannot pay for n rows of length d (few rows or short rows), so a
// caller need not turn its rows into columns to ask.
bool projection_may_pay(Eigen::Index n, Eigen::Index d);

// The projection of the rows given as columns (D x n, kept in the result): `basis` has no
// columns when it would not pay (projection_may_pay false, or rows far from any
// low-dimensional subspace). The directions come from an even subsample of the rows; their
// quality only changes the speed, never the lists.
RowProjection projected_neighbors_plan(Eigen::MatrixXd by_column);

// Each row's k nearest other rows by Euclidean distance, nearest first, ties to the lower
// index (k clamped to [1, n - 1]), through `projection` (with basis columns). Empty lists
// once cancelled. `squared` (optional) gets each list's squared distances, in list order,
// computed as (col(i) - col(j)).squaredNorm() (the same number from either end).
std::vector<std::vector<int>> nearest_rows_projected(
    const RowProjection& projection, int k, CancelFlag cancel = nullptr,
    std::vector<std::vector<double>>* squared = nullptr);

// For every row, the other rows within epsilon, by index, through `projection`.
std::vector<std::vector<int>> rows_within_projected(const RowProjection& projection, double epsilon,
                                                    CancelFlag cancel = nullptr);

}  // namespace manimo
