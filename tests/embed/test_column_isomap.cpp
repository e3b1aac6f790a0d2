// Exact ISOMAP of feature columns (core/embed/column_isomap.h) against isomap() of the full
// distance matrix: the same graph, k and notes, and coordinates equal to rounding.
#include <doctest/doctest.h>

#include <Eigen/QR>
#include <random>

#include "core/embed/column_isomap.h"
#include "core/embed/features.h"
#include "core/embed/isomap.h"
#include "core/embed/neighbor_graph.h"
#include "point_sets.h"

using namespace manimo;

namespace {
// A 3-D swiss roll placed in 120 dimensions by a random orthonormal map, plus a little noise:
// rows near a low-dimensional subspace, as the dense samples of a space are.
Eigen::MatrixXd embedded_roll(int n, double noise) {
  const Eigen::MatrixXd roll = test::swiss_roll(n, 5);
  std::mt19937 rng(9);
  std::normal_distribution<double> g(0.0, 1.0);
  Eigen::MatrixXd m(120, 3);
  for (int i = 0; i < m.size(); ++i) m.data()[i] = g(rng);
  const Eigen::MatrixXd q =
      Eigen::HouseholderQR<Eigen::MatrixXd>(m).householderQ() * Eigen::MatrixXd::Identity(120, 3);
  Eigen::MatrixXd rows = roll * q.transpose();
  for (int i = 0; i < rows.size(); ++i) rows.data()[i] += noise * g(rng);
  return rows;
}

// The largest difference between two coordinate sets after matching each column's sign.
double signed_difference(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  double worst = 0;
  for (Eigen::Index c = 0; c < a.cols(); ++c) {
    const double s = a.col(c).dot(b.col(c)) < 0 ? -1.0 : 1.0;
    worst = std::max(worst, (a.col(c) - s * b.col(c)).cwiseAbs().maxCoeff());
  }
  return worst;
}
}  // namespace

TEST_CASE("ISOMAP of columns equals isomap of the distance matrix") {
  const Eigen::MatrixXd rows = embedded_roll(1200, 1e-4);
  RowProjection plan = projected_neighbors_plan(rows.transpose());
  REQUIRE(plan.basis.cols() > 0);
  IsomapOptions o;
  o.neighbors = 8;
  auto by_columns = isomap_of_columns(std::move(plan), o);
  REQUIRE_MESSAGE(by_columns.ok(), by_columns.error());
  const Eigen::MatrixXd d = pairwise_distances(rows);
  auto full = isomap(d, o);
  REQUIRE(full.ok());
  const NeighborGraph g = knn_graph(d, 8);
  CHECK(by_columns->graph.offsets == g.offsets);
  CHECK(by_columns->graph.targets == g.targets);
  // The weights are direct distances (the matrix's Gram form is off by up to about
  // 1e-16 |x|^2 / d: 1e-11 relative here).
  for (int i = 0; i < g.node_count; ++i)
    for (int e = g.offsets[i]; e < g.offsets[i + 1]; ++e) {
      const double direct = (rows.row(i) - rows.row(g.targets[e])).norm();
      REQUIRE(by_columns->graph.weights[e] == doctest::Approx(direct).epsilon(1e-14));
      REQUIRE(g.weights[e] == doctest::Approx(direct).epsilon(1e-9));
    }
  CHECK(by_columns->iso.neighbors_used == 8);
  CHECK(by_columns->iso.notes == full->notes);
  const double extent = full->coords.cwiseAbs().maxCoeff();
  CHECK(signed_difference(by_columns->iso.coords, full->coords) < 1e-9 * extent);
  CHECK((by_columns->iso.geodesic - full->geodesic).cwiseAbs().maxCoeff() <
        1e-9 * full->geodesic.maxCoeff());
  REQUIRE(by_columns->iso.residual_variance.size() == full->residual_variance.size());
  for (size_t k = 0; k < full->residual_variance.size(); ++k)
    CHECK(by_columns->iso.residual_variance[k] ==
          doctest::Approx(full->residual_variance[k]).epsilon(1e-9));
}

TEST_CASE("ISOMAP of columns: the default k, its note, and the errors of isomap") {
  const Eigen::MatrixXd rows = embedded_roll(1100, 1e-4);
  IsomapOptions o;
  auto r = isomap_of_columns(projected_neighbors_plan(rows.transpose()), o);
  REQUIRE_MESSAGE(r.ok(), r.error());
  CHECK(r->iso.neighbors_used == default_neighbor_count(1100));
  REQUIRE(!r->iso.notes.empty());
  CHECK(r->iso.notes[0] == "k = 12 neighbours (default for 1100 samples)");
  o.dims = 0;
  CHECK(isomap_of_columns(projected_neighbors_plan(rows.transpose()), o).error() ==
        "ISOMAP needs at least 1 dimension, got 0");
  o.dims = 2;
  o.neighbors = -1;
  CHECK(isomap_of_columns(projected_neighbors_plan(rows.transpose()), o).error() ==
        "ISOMAP: the neighbour count must be positive, got -1");
  // Rows too few for a projection: the caller keeps the distance matrix.
  o.neighbors = 0;
  CHECK_FALSE(isomap_of_columns(projected_neighbors_plan(rows.topRows(500).transpose()), o).ok());
}
