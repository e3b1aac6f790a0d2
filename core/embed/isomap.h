// ISOMAP (Tenenbaum et al. 2000): neighbour graph, Dijkstra geodesics, classical MDS.
//
// Steps: (1) the undirected k-NN graph (or epsilon ball) of the feature distances
// (core/neighbor_graph.h); (2) geodesic distances by Dijkstra from every node, in parallel
// (core/geodesic.h); (3) classical MDS of the geodesics with the top eigenpairs from Spectra
// (core/mds.h); (4) residual variances for d = 1..5.
#pragma once
#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/base/progress.h"
#include "core/base/result.h"

namespace manimo {

struct IsomapOptions {
  int dims = 2;
  int neighbors = 0;     // k of the k-NN graph; 0 = default_neighbor_count(n) (neighbor_graph.h)
  double epsilon = 0.0;  // > 0: epsilon-ball graph instead of k-NN
  bool raise_k_until_connected = true;  // k-NN only; otherwise a disconnected graph is an error
  CancelFlag cancel =
      nullptr;  // set: isomap stops within a chunk of Dijkstra runs (kCancelledError)
};

// Valid when coords is n x dims, geodesic n x n (symmetric, finite, zero diagonal) and
// eigenvalues[k] belongs to coords' column k (for k < dims).
// Where the time went (seconds; CPU is the whole process's, all threads).
struct IsomapTimings {
  double check_s = 0, graph_s = 0, geodesic_s = 0, mds_s = 0;
  double check_cpu_s = 0, graph_cpu_s = 0, geodesic_cpu_s = 0, mds_cpu_s = 0;
};

struct IsomapResult {
  Eigen::MatrixXd coords;       // n x dims
  Eigen::MatrixXd geodesic;     // n x n graph distances
  int neighbors_used = 0;       // 0 for an epsilon graph
  double epsilon_used = 0.0;    // 0 for a k-NN graph
  int components_at_start = 1;  // connected components of the graph with the requested k
  // Entry d - 1 for d = 1..5 (fewer when n - 1 < 5): 1 - R^2 between the geodesic distances
  // and the Euclidean distances of the first d coordinates, R the Pearson correlation over
  // all pairs i < j (Tenenbaum et al. 2000, Fig. 2; the paper's Fig. 2c).
  std::vector<double> residual_variance;
  std::vector<double> eigenvalues;  // top eigenvalues of the centred Gram matrix, descending
  std::vector<std::string> notes;   // e.g. "graph had 3 components at k=5; raised k to 8"
  IsomapTimings timings;            // mds_s includes the residual variances
};

// The checks every ISOMAP of n samples makes of its options first: dims >= 1, at least
// max(3, dims + 1) samples, neighbors >= 0, a finite epsilon >= 0 (one line each).
Status check_isomap_options(int n, const IsomapOptions& options);

// `distances`: n x n symmetric feature distances. Errors (one line each): fewer than
// dims + 1 samples (at least 3), a non-square/non-symmetric/negative/non-finite matrix, all
// distances zero, an epsilon graph that is disconnected (names the component count), a k-NN
// graph that is disconnected when raise_k_until_connected is false.
Result<IsomapResult> isomap(const Eigen::MatrixXd& distances, const IsomapOptions& options);

// The same, taking the matrix over: once the neighbour graph is built, its memory holds the
// geodesic distances (one n x n matrix less, and no fresh pages to fault in). `distances` is
// left empty once the geodesics start, also when a later step fails (and when cancelled
// before them, it may still hold the matrix: do not read it after the call).
Result<IsomapResult> isomap(Eigen::MatrixXd&& distances, const IsomapOptions& options);

// 1 - R^2 between the pairwise entries (i < j) of `geodesic` and of the Euclidean distances
// between the rows of `coords`. 1 when either has no variance.
double residual_variance(const Eigen::MatrixXd& geodesic, const Eigen::MatrixXd& coords);

// residual_variance(geodesic, coords.leftCols(d)) for d = 1..coords.cols(), in one pass.
std::vector<double> residual_variances(const Eigen::MatrixXd& geodesic,
                                       const Eigen::MatrixXd& coords);

}  // namespace manimo
