// ISOMAP of feature rows without n x n matrices (the re-embedding of large dense sets):
// the neighbour lists and graph equal those of the full distance matrix; the landmark
// embedding stays close to exact ISOMAP; k is raised for a split set; cancel stops it.
#include <doctest/doctest.h>

#include <atomic>

#include "core/embed/features.h"
#include "core/embed/isomap.h"
#include "core/embed/large_isomap.h"
#include "core/embed/neighbor_graph.h"
#include "point_sets.h"
#include "procrustes.h"

using namespace manimo;
using manimo::test::procrustes_error;
using manimo::test::random_points;
using manimo::test::swiss_roll;

namespace {
// Rows in a high dimension like motion features, with exact duplicates (near-zero pairs the
// Gram form must recompute) and ties.
Eigen::MatrixXd feature_like_rows() {
  Eigen::MatrixXd p = random_points(400, 60, 7);
  p.row(10) = p.row(3);
  p.row(11) = p.row(3);
  p.row(20) = p.row(4) + Eigen::RowVectorXd::Constant(60, 1e-9);
  return p * 50.0;  // large norms relative to the differences of the near pairs
}
}  // namespace

TEST_CASE("nearest_rows and their graph equal the k-NN graph of the full distance matrix") {
  const Eigen::MatrixXd p = feature_like_rows();
  const Eigen::MatrixXd d = pairwise_distances(p);
  for (int k : {1, 5, 12}) {
    CAPTURE(k);
    const auto lists = nearest_rows(p, k);
    REQUIRE(lists.size() == 400);
    for (int i : {0, 3, 4, 10, 20, 399}) {
      REQUIRE(lists[i].size() == static_cast<size_t>(k));
      // Nearest first, none of them the row itself, and no other row strictly nearer than the
      // k-th (an independent check on the full matrix).
      for (int m = 0; m < k; ++m) CHECK(lists[i][m] != i);
      for (int m = 1; m < k; ++m) CHECK(d(i, lists[i][m - 1]) <= d(i, lists[i][m]) + 1e-12);
      const double kth = d(i, lists[i][k - 1]);
      int nearer = 0;
      for (int j = 0; j < 400; ++j)
        if (j != i && d(i, j) < kth - 1e-9) ++nearer;
      CHECK(nearer <= k - 1);
    }
    const NeighborGraph a = graph_of_row_lists(p, lists, k);
    const NeighborGraph b = knn_graph(d, k);
    CHECK(a.offsets == b.offsets);
    CHECK(a.targets == b.targets);
    REQUIRE(a.weights.size() == b.weights.size());
    for (size_t e = 0; e < a.weights.size(); ++e)
      CHECK(a.weights[e] == doctest::Approx(b.weights[e]).epsilon(1e-9));
  }
  // Duplicates are each other's nearest at distance 0.
  const auto one = nearest_rows(p, 2);
  CHECK((one[3] == std::vector<int>{10, 11}));
}

TEST_CASE("landmark ISOMAP of rows stays close to exact ISOMAP of the same rows") {
  const Eigen::MatrixXd p = swiss_roll(2000, 3);
  IsomapOptions o;
  o.neighbors = 8;
  auto exact = isomap(pairwise_distances(p), o);
  REQUIRE(exact);
  auto large = landmark_isomap_of_rows(p, o, 300);
  REQUIRE(large);
  CHECK(large->neighbors_used == 8);
  CHECK(large->geodesic.size() == 0);
  REQUIRE(large->coords.rows() == 2000);
  REQUIRE(large->coords.cols() == 2);
  const double err = procrustes_error(exact->coords, large->coords);
  MESSAGE("landmark (300 of 2000) vs exact Procrustes error: " << err);
  CHECK(err < 0.01);
  REQUIRE(large->residual_variance.size() == exact->residual_variance.size());
  for (size_t d = 0; d < exact->residual_variance.size(); ++d)
    CHECK(large->residual_variance[d] ==
          doctest::Approx(exact->residual_variance[d]).epsilon(0.1).scale(0.01));
  CHECK(large->notes.back().find("landmark ISOMAP with 300 landmarks") != std::string::npos);
}

TEST_CASE("landmark ISOMAP of rows: a split set raises k; too few rows and cancel are errors") {
  Eigen::MatrixXd p = random_points(200, 3, 5);
  p.bottomRows(100).array() += 50.0;  // two clusters far apart
  IsomapOptions o;
  o.neighbors = 4;
  auto r = landmark_isomap_of_rows(p, o, 50);
  REQUIRE(r);
  CHECK(r->neighbors_used > 4);
  CHECK(r->notes.front().find("components at k=4; raised k to") != std::string::npos);
  o.raise_k_until_connected = false;
  auto strict = landmark_isomap_of_rows(p, o, 50);
  REQUIRE_FALSE(strict);
  CHECK(strict.error() ==
        "ISOMAP: the 4-nearest-neighbour graph has 2 connected components; "
        "use a larger k");

  auto few = landmark_isomap_of_rows(p.topRows(2), IsomapOptions{}, 50);
  REQUIRE_FALSE(few);
  CHECK(few.error() == "ISOMAP in 2 dimensions needs at least 3 samples, got 2");

  std::atomic<bool> cancel{true};
  IsomapOptions c;
  c.cancel = &cancel;
  auto cancelled = landmark_isomap_of_rows(swiss_roll(500, 1), c, 50);
  REQUIRE_FALSE(cancelled);
  CHECK(cancelled.error() == kCancelledError);
}
