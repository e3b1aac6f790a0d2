// Classical MDS (core/embed/mds.h) recovering configurations whose coordinates are known,
// and the double-centred Gram matrix against its definition.
#include <doctest/doctest.h>

#include <cmath>

#include "core/embed/mds.h"
#include "point_sets.h"
#include "procrustes.h"

using namespace manimo;
using manimo::test::euclidean;
using manimo::test::procrustes_error;
using manimo::test::random_points;

TEST_CASE("classical MDS recovers a planar configuration up to rigid motion") {
  const Eigen::MatrixXd p = random_points(30, 2, 3) * 5.0;
  auto r = classical_mds(euclidean(p), 2);
  REQUIRE(r.ok());
  CHECK(procrustes_error(p, r->coords) < 1e-10);
  CHECK(r->eigenvalues.size() == 2);
  // The eigenvalues of B are the variances of the centred configuration along its axes
  // times n: their sum is the total sum of squares.
  const Eigen::MatrixXd c = p.rowwise() - p.colwise().mean();
  CHECK(r->eigenvalues.sum() == doctest::Approx(c.squaredNorm()).epsilon(1e-10));
}

TEST_CASE("classical MDS of points on a line gives their centred positions") {
  // 0, 1, 3, 6 on a line: the one coordinate is x - mean(x) = -2.5, -1.5, 0.5, 3.5 (up to
  // sign; the sign rule makes the largest-magnitude eigenvector entry positive).
  Eigen::MatrixXd p(4, 1);
  p << 0, 1, 3, 6;
  auto r = classical_mds(euclidean(p), 1);
  REQUIRE(r.ok());
  REQUIRE(r->coords.rows() == 4);
  REQUIRE(r->coords.cols() == 1);
  const Eigen::Vector4d expected(-2.5, -1.5, 0.5, 3.5);
  for (int i = 0; i < 4; ++i) CHECK(r->coords(i, 0) == doctest::Approx(expected(i)).epsilon(1e-10));
  CHECK(r->eigenvalues(0) == doctest::Approx(expected.squaredNorm()).epsilon(1e-10));
}

TEST_CASE("eigenpairs are descending, orthonormal and satisfy B v = lambda v") {
  const Eigen::MatrixXd p = random_points(20, 3, 7) * Eigen::Vector3d(4, 2, 1).asDiagonal();
  const Eigen::MatrixXd d = euclidean(p);
  auto r = classical_mds(d, 2, 3);
  REQUIRE(r.ok());
  REQUIRE(r->eigenvalues.size() == 3);
  CHECK(r->coords.cols() == 2);
  CHECK(r->eigenvalues(0) >= r->eigenvalues(1));
  CHECK(r->eigenvalues(1) >= r->eigenvalues(2));
  const Eigen::MatrixXd& v = r->eigenvectors;
  CHECK((v.transpose() * v - Eigen::MatrixXd::Identity(3, 3)).cwiseAbs().maxCoeff() < 1e-10);
  const Eigen::MatrixXd b = double_centred_gram(d);
  for (int k = 0; k < 3; ++k) {
    CHECK((b * v.col(k) - r->eigenvalues(k) * v.col(k)).norm() < 1e-8);
    Eigen::Index at = 0;
    v.col(k).cwiseAbs().maxCoeff(&at);
    CHECK(v(at, k) > 0);
  }
  for (int k = 0; k < 2; ++k)
    CHECK((r->coords.col(k) - std::sqrt(r->eigenvalues(k)) * v.col(k)).norm() < 1e-10);
}

TEST_CASE("the double-centred Gram matrix of Euclidean distances is the centred inner products") {
  const Eigen::MatrixXd p = random_points(12, 3, 5);
  const Eigen::MatrixXd c = p.rowwise() - p.colwise().mean();
  const Eigen::MatrixXd expected = c * c.transpose();
  CHECK((double_centred_gram(euclidean(p)) - expected).cwiseAbs().maxCoeff() < 1e-12);
}

TEST_CASE("classical MDS with more dimensions than the data has gives zero, not NaN") {
  const Eigen::MatrixXd p = random_points(10, 2, 4);
  auto r = classical_mds(euclidean(p), 4);
  REQUIRE(r.ok());
  CHECK(r->coords.allFinite());
  CHECK(r->coords.col(2).norm() < 1e-6);
  CHECK(r->coords.col(3).norm() < 1e-6);
}

TEST_CASE("classical MDS refuses more dimensions than n - 1") {
  auto r = classical_mds(euclidean(random_points(3, 2, 1)), 3);
  CHECK_FALSE(r.ok());
}
