// Landmark ISOMAP against exact ISOMAP: with every point a landmark it is classical MDS of
// the full geodesics (de Silva & Tenenbaum's triangulation reproduces the landmarks); with
// few landmarks on a Swiss roll it stays close; MaxMin picks spread landmarks; errors.
#include <doctest/doctest.h>

#include <cmath>
#include <random>
#include <set>

#include "core/embed/geodesic.h"
#include "core/embed/isomap.h"
#include "core/embed/landmark_isomap.h"
#include "core/embed/mds.h"
#include "core/embed/neighbor_graph.h"
#include "point_sets.h"
#include "procrustes.h"

using namespace manimo;
using manimo::test::procrustes_error;
using manimo::test::swiss_roll;

TEST_CASE("landmark ISOMAP with every point a landmark equals exact ISOMAP") {
  const Eigen::MatrixXd p = swiss_roll(300, 1);
  const NeighborGraph g = knn_graph_of_points(p, 8);
  auto exact = classical_mds(geodesic_distances(g), 2);
  REQUIRE(exact);
  auto lm = landmark_isomap(g, 300, 2);
  REQUIRE(lm);
  CHECK(lm->landmarks.size() == 300);
  CHECK(procrustes_error(exact->coords, lm->coords) < 1e-9);
  CHECK(lm->eigenvalues[0] == doctest::Approx(exact->eigenvalues[0]).epsilon(1e-9));
}

TEST_CASE("landmark ISOMAP with 60 landmarks of 1500 points stays close to exact ISOMAP") {
  const Eigen::MatrixXd p = swiss_roll(1500, 2);
  const NeighborGraph g = knn_graph_of_points(p, 8);
  const Eigen::MatrixXd geo = geodesic_distances(g);
  auto exact = classical_mds(geo, 2);
  REQUIRE(exact);
  auto lm = landmark_isomap(g, 60, 2);
  REQUIRE(lm);
  const double err = procrustes_error(exact->coords, lm->coords);
  MESSAGE("landmark vs exact Procrustes error: " << err);
  CHECK(err < 0.05);
  // The landmark rows are the exact geodesic rows; MaxMin never picks a point twice.
  REQUIRE(lm->landmark_geodesic.rows() == 60);
  for (int l = 0; l < 60; ++l)
    CHECK((lm->landmark_geodesic.row(l).transpose() - geo.col(lm->landmarks[l]))
              .cwiseAbs()
              .maxCoeff() < 1e-9 * geo.maxCoeff());
  CHECK(std::set<int>(lm->landmarks.begin(), lm->landmarks.end()).size() == 60);
  CHECK(lm->landmarks[0] == 0);
  // MaxMin: the second landmark is the point farthest from the first.
  Eigen::Index far = 0;
  geo.col(0).maxCoeff(&far);
  CHECK(lm->landmarks[1] == static_cast<int>(far));
}

TEST_CASE("landmark ISOMAP errors: disconnected graph, too few points") {
  Eigen::MatrixXd p(6, 1);
  p << 0, 1, 2, 100, 101, 102;
  auto r = landmark_isomap(knn_graph_of_points(p, 2), 4, 2);
  REQUIRE_FALSE(r);
  CHECK(r.error().find("not connected") != std::string::npos);
  auto few = landmark_isomap(knn_graph_of_points(p.topRows(2), 1), 4, 2);
  REQUIRE_FALSE(few);
  CHECK(few.error().find("needs at least 3 points") != std::string::npos);
}
