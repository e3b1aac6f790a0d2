// Exact ISOMAP of feature rows given as columns, without their n x n distance matrix. The
// dense samples of a space (blends of a few clips) lie near a low-dimensional subspace, so
// their k-NN lists come through a projection (projected_neighbors.h) instead of all n^2
// distances: at n = 2000 the Gram products of pairwise_distances were a third of a build's
// CPU and its matrix 32 MB. The geodesics, MDS and residual variances are isomap()'s; the
// graph's weights are direct distances (pairwise_distances's Gram form may differ from them
// in the last bits, so the coordinates agree with isomap(pairwise_distances(rows)) to
// rounding, not bit for bit).
#pragma once
#include <Eigen/Core>

#include "core/base/result.h"
#include "core/embed/isomap.h"
#include "core/embed/neighbor_graph.h"
#include "core/embed/projected_neighbors.h"

namespace manimo {

struct ColumnIsomap {
  IsomapResult iso;
  NeighborGraph graph;  // the graph the geodesics were computed on
};

// isomap(pairwise_distances(plan.by_column^T), options), for a plan with basis columns (else
// an error: the caller keeps the distance-matrix form). The same option checks, notes, k
// raising and errors. `plan` is freed once the graph is made, before the geodesics' matrix.
Result<ColumnIsomap> isomap_of_columns(RowProjection plan, const IsomapOptions& options);

}  // namespace manimo
