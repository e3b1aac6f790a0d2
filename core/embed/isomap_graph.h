// The neighbour graph all ISOMAP forms build on (exact: core/embed/isomap.h, from a distance
// matrix; landmark: core/embed/large_isomap.h, from feature rows): the epsilon ball, or the
// k-NN graph with k raised until connected, and the notes and errors that go with it.
#pragma once
#include <Eigen/Core>
#include <functional>
#include <string>
#include <vector>

#include "core/base/result.h"
#include "core/embed/isomap.h"
#include "core/embed/neighbor_graph.h"

namespace manimo {

struct IsomapGraph {
  NeighborGraph graph;
  int neighbors_used = 0;       // 0 for an epsilon graph
  double epsilon_used = 0.0;    // 0 for a k-NN graph
  int components_at_start = 1;  // with the requested k
  std::vector<std::string> notes;
};

// `knn(k)` gives the k-NN graph of the n samples, `epsilon_ball()` the options' epsilon graph.
// Errors: a disconnected epsilon graph; a disconnected k-NN graph when
// options.raise_k_until_connected is false; cancellation (kCancelledError).
Result<IsomapGraph> isomap_graph(int n, const IsomapOptions& options,
                                 const std::function<NeighborGraph(int k)>& knn,
                                 const std::function<NeighborGraph()>& epsilon_ball);

// Steps 2-4 of ISOMAP (isomap.h) on a chosen graph: geodesics (written over `storage` when it
// holds n x n entries, as geodesic_distances), classical MDS, residual variances; the choice's
// k, epsilon and notes. The timings have the geodesic and MDS stages only.
Result<IsomapResult> isomap_of_graph(const IsomapGraph& chosen, const IsomapOptions& options,
                                     Eigen::MatrixXd&& storage = Eigen::MatrixXd());

// Copies the choice (k or epsilon used, components at start, notes) into an ISOMAP result.
void record_graph_choice(const IsomapGraph& chosen, IsomapResult& r);

}  // namespace manimo
