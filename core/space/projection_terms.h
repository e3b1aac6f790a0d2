// What projecting a clip into a space needs without re-running its ISOMAP (stored in the
// space file from version 4). The ISOMAP out-of-sample extension (core/embed/projection.h)
// places a clip from its feature distances delta to the embedded samples:
//
//   g_t = min over the clip's graph neighbours i (its k nearest samples, or those within
//         epsilon) of delta_i + G(i, t)
//   y   = -1/2 * A^T (g^2 - mu) + offset
//
// G, the n x n geodesics, is not stored: g is one Dijkstra run over the stored neighbour
// graph started from the clip's neighbours (geodesic_from_sources). mu holds the column means
// of G^2, A the MDS axis weights v_k / sqrt(lambda_k) already turned into the space's
// coordinates (the final space is the ISOMAP rotated onto the clips' first embedding), so
// y lands in Space::coords directly. The clip's k nearest samples are found without the
// features of every sample: the exact feature distances from a few pivot clips to every
// sample bound delta_i from below (|delta_p - D(p, i)| <= delta_i, the triangle inequality;
// the LAESA search of Mico, Oncina and Vidal 1994), so only the samples whose bound beats the
// k-th distance found so far are compared. The result equals the full computation (the same
// neighbours, the same sums up to rounding).
#pragma once
#include <Eigen/Core>
#include <vector>

#include "core/base/result.h"
#include "core/embed/isomap.h"
#include "core/embed/neighbor_graph.h"

namespace manimo {

constexpr int kMaxProjectionPivots = 32;

// Valid when: samples >= 1 (0 means "none stored"); graph has `samples` nodes, is connected,
// with finite non-negative weights; mean_sq_geodesic has `samples` finite entries;
// axis_weights is samples x dims and offset 1 x dims, finite; pivots are distinct clip
// indices and pivot_distances is pivots x samples, finite and >= 0.
struct ProjectionTerms {
  int samples = 0;      // the embedded samples: the space's first `samples` (placed ones excluded)
  NeighborGraph graph;  // the final ISOMAP's graph (weights: feature distances)
  Eigen::VectorXd mean_sq_geodesic;  // mu
  Eigen::MatrixXd axis_weights;      // A, in the space's coordinates
  Eigen::RowVectorXd offset;         // where y = 0 of the ISOMAP lands in the space
  std::vector<int> pivots;           // clip indices, farthest first
  Eigen::MatrixXd pivot_distances;   // D(p, i): exact feature distances

  bool stored() const { return samples > 0; }
};

// Up to kMaxProjectionPivots of the first `clip_count` rows of `features` (one row per
// embedded sample; `distances` their pairwise distances), each the farthest from those
// before, with their exact distances to every row. Taken before the ISOMAP so the features
// need not be kept through it.
struct ProjectionPivots {
  std::vector<int> pivots;
  Eigen::MatrixXd distances;  // pivots x rows
};
ProjectionPivots choose_projection_pivots(const Eigen::MatrixXd& features,
                                          const Eigen::MatrixXd& distances, int clip_count);

// The same from the features as columns (D x n, feature_columns), every distance computed
// directly (choose_projection_pivots takes the clips' distances from `distances`).
ProjectionPivots choose_projection_pivots_of_columns(const Eigen::MatrixXd& by_column,
                                                     int clip_count);

// The terms of an ISOMAP run on `distances` whose coordinates were then mapped rigidly onto
// `coords` (the space's coordinates of those samples).
ProjectionTerms make_projection_terms(const IsomapResult& iso, const Eigen::MatrixXd& distances,
                                      const Eigen::MatrixXd& coords, ProjectionPivots pivots);
// The same with the ISOMAP's graph given (the graph `distances` would give).
ProjectionTerms make_projection_terms(const IsomapResult& iso, NeighborGraph graph,
                                      const Eigen::MatrixXd& coords, ProjectionPivots pivots);

// Ok when `terms` is valid (see above) for a space of `clip_count` clips, `embedded`
// embedded samples and `dims` dimensions, else the first problem.
Status validate_projection_terms(const ProjectionTerms& terms, int clip_count, int embedded,
                                 int dims);

}  // namespace manimo
