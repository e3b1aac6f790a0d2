// Geodesic (graph shortest-path) distances for ISOMAP: Dijkstra from every node of the
// neighbour graph, reusing the rows already found (Peng et al. 2012, "A fast algorithm to
// find all-pairs shortest paths in complex networks").
//
// Sources are taken in a fixed pseudo-random order. When the search from s settles a node u
// whose own row is already known, every node whose shortest path runs through u gets its
// distance at once from that row (d(s, u) + d(u, v), one vectorised pass), and none of them
// is expanded: only the nodes whose paths avoid all known sources go through the heap. Once a
// few hundred rows are known that is a small neighbourhood of s. Each pair is computed once,
// in the source that comes first, so the matrix is symmetric by construction.
// Deterministic: the sources run in chunks of 8, each on one thread in order; a source reuses
// the rows of the sources before it in its chunk and of all chunks but the 3 before its own
// (which may still be running elsewhere), so the result never depends on the threads.
#pragma once
#include <Eigen/Core>
#include <vector>

#include "core/base/progress.h"
#include "core/embed/neighbor_graph.h"

namespace manimo {

// n x n matrix of shortest-path lengths; +infinity between nodes of different components.
// Exactly symmetric with a zero diagonal. Equal to plain Dijkstra up to rounding (a path
// found two ways whose lengths differ by under 1e-12 relative may be summed either way).
// With `cancel` set the remaining sources are skipped (the matrix is then incomplete: the
// caller checks the flag and discards it).
Eigen::MatrixXd geodesic_distances(const NeighborGraph& graph, CancelFlag cancel = nullptr);

// The same, written over `storage` when it holds n x n entries (a matrix no longer needed,
// such as the feature distances the graph was built from): memory already touched costs
// nothing to fault in again, while a fresh 128 MB matrix (n = 4000) costs 0.1-0.3 s of page
// zeroing on a busy machine. Otherwise a fresh matrix.
Eigen::MatrixXd geodesic_distances(const NeighborGraph& graph, Eigen::MatrixXd&& storage,
                                   CancelFlag cancel = nullptr);

// Shortest-path lengths from `source` to every node (plain Dijkstra; +infinity when
// unreachable). One row of geodesic_distances; used for landmarks and as its reference.
Eigen::VectorXd geodesic_row(const NeighborGraph& graph, int source);

// The same lengths when some nodes' rows are already known (landmark ISOMAP's earlier
// landmarks): known_row[u] points at u's distances to every node, or is null. As in
// geodesic_distances, settling such a node hands its row on at once (d(source, u) + d(u, v),
// one vectorised pass) and the nodes it reaches first are not expanded. Equal to
// geodesic_row up to rounding (a length may be summed through the known node instead of
// along the path: under 1e-12 relative).
Eigen::VectorXd geodesic_row_reusing(const NeighborGraph& graph, int source,
                                     const std::vector<const double*>& known_row);

// The graph with its nodes renumbered in breadth-first order (from node 0, then from the
// lowest node not reached yet), so a search's neighbours of neighbours sit close in memory:
// on samples in random order (dense resampling makes them so) Dijkstra runs faster on it.
// order[p] is the original node numbered p, position its inverse. The shortest-path lengths
// are the same numbers (a Dijkstra result does not depend on the numbering).
struct RenumberedGraph {
  NeighborGraph graph;
  std::vector<int> order, position;
};
RenumberedGraph breadth_first_renumbered(const NeighborGraph& graph);

// Shortest-path lengths from a point outside the graph joined to node sources[i] by an edge
// of length start[i]: min over i of start[i] + d(sources[i], t), in one Dijkstra run (the
// out-of-sample geodesics of core/embed/projection.h without the n x n matrix).
Eigen::VectorXd geodesic_from_sources(const NeighborGraph& graph, const std::vector<int>& sources,
                                      const std::vector<double>& start);

}  // namespace manimo
