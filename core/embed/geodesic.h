// Geodesic (graph shortest-path) distances for ISOMAP: Dijkstra from every node of the
// neighbour graph, the sources shared among threads.
#pragma once
#include <Eigen/Core>

#include "core/embed/neighbor_graph.h"

namespace manimo {

// n x n matrix of shortest-path lengths; +infinity between nodes of different components.
// Exactly symmetric (the two directions of a pair may sum a path in a different order; the
// smaller is kept) with a zero diagonal.
Eigen::MatrixXd geodesic_distances(const NeighborGraph& graph);

}  // namespace manimo
