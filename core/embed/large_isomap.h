// ISOMAP of feature rows too many for n x n matrices: the re-embedding of a large dense set.
// Exact ISOMAP holds the feature distances and the geodesics, 16 n^2 bytes (1.6 GB at
// n = 10000); this holds a tile of the Gram matrix per thread, the neighbour lists and M
// geodesic rows: the k-NN (or epsilon) graph from row tiles, landmark ISOMAP on it (de Silva
// & Tenenbaum 2003, core/embed/landmark_isomap.h), residual variances over the landmark
// rows. The coordinates approximate exact ISOMAP's (tests/embed/test_large_isomap.cpp
// measures how closely).
#pragma once
#include <Eigen/Core>
#include <vector>

#include "core/base/progress.h"
#include "core/base/result.h"
#include "core/embed/isomap.h"
#include "core/embed/isomap_graph.h"
#include "core/embed/neighbor_graph.h"
#include "core/embed/projected_neighbors.h"

namespace manimo {

// Each row's `k` nearest other rows under Euclidean distance, nearest first (ties: the
// lower index): the lists knn_graph(pairwise_distances(rows), k) is made of. k is clamped
// to [1, n - 1]. Empty lists once cancelled.
std::vector<std::vector<int>> nearest_rows(const Eigen::MatrixXd& rows, int k,
                                           CancelFlag cancel = nullptr);

// For every row, the other rows within `epsilon`, by index.
std::vector<std::vector<int>> rows_within(const Eigen::MatrixXd& rows, double epsilon,
                                          CancelFlag cancel = nullptr);

// The symmetric graph of such lists (the first k of each), weighted by exact distances.
NeighborGraph graph_of_row_lists(const Eigen::MatrixXd& rows,
                                 const std::vector<std::vector<int>>& lists, int k);
// The same with the rows given as columns (D x n, as RowProjection::by_column). `squared`
// (optional): the lists' squared distances as nearest_rows_projected gives them, used
// instead of computing the weights again (the same numbers).
NeighborGraph graph_of_column_lists(const Eigen::MatrixXd& by_column,
                                    const std::vector<std::vector<int>>& lists, int k,
                                    const std::vector<std::vector<double>>* squared = nullptr);

// The ISOMAP graph (isomap_graph.h: k raised until connected, or the epsilon ball) of the
// rows given as columns in `plan` (projected_neighbors.h): lists through the projection when
// it has a basis, else from all-pairs tiles; weights are direct distances.
Result<IsomapGraph> isomap_graph_of_columns(const RowProjection& plan,
                                            const IsomapOptions& options);

// isomap(pairwise_distances(rows), options) computed as above with `landmarks` landmarks:
// the same options, notes, k raising and errors; `geodesic` is left empty (0 x 0) and the
// residual variances are over the pairs (landmark, point).
Result<IsomapResult> landmark_isomap_of_rows(const Eigen::MatrixXd& rows,
                                             const IsomapOptions& options, int landmarks);
// The same with the rows given as columns (D x n, as feature_columns makes them): no copy
// of the rows is made when they lie near a low-dimensional subspace.
Result<IsomapResult> landmark_isomap_of_columns(Eigen::MatrixXd by_column,
                                                const IsomapOptions& options, int landmarks);

}  // namespace manimo
