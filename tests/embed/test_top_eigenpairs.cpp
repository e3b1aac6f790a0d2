// top_eigenpairs (core/embed/top_eigenpairs.h): against Eigen's dense solver on matrices with
// a known spectrum, including exact zero eigenvalues (Spectra's weak spot) and both paths.
#include <doctest/doctest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/QR>
#include <random>

#include "core/embed/top_eigenpairs.h"

using namespace manimo;

namespace {
// Q diag(spectrum) Q^T with a random orthogonal Q.
Eigen::MatrixXd with_spectrum(const Eigen::VectorXd& spectrum, unsigned seed) {
  const Eigen::Index n = spectrum.size();
  std::mt19937 rng(seed);
  std::normal_distribution<double> g;
  Eigen::MatrixXd a(n, n);
  for (Eigen::Index i = 0; i < a.size(); ++i) a.data()[i] = g(rng);
  const Eigen::MatrixXd q = Eigen::HouseholderQR<Eigen::MatrixXd>(a).householderQ();
  const Eigen::MatrixXd b = q * spectrum.asDiagonal() * q.transpose();
  return 0.5 * (b + b.transpose());
}
}  // namespace

TEST_CASE("the top eigenpairs match the spectrum, by Lanczos and by the dense solver") {
  for (int n : {40, 300}) {  // under and over the Lanczos threshold
    CAPTURE(n);
    // Five clear values, then exact zeros and a few negatives (as a centred Gram has).
    Eigen::VectorXd spectrum = Eigen::VectorXd::Zero(n);
    spectrum.head(5) << 50, 20, 9, 4, 2;
    spectrum.tail(3) << -0.5, -0.25, -0.1;
    const Eigen::MatrixXd b = with_spectrum(spectrum, 7u + n);
    Eigen::VectorXd values;
    Eigen::MatrixXd vectors;
    REQUIRE(top_eigenpairs(b, 5, values, vectors));
    REQUIRE(values.size() == 5);
    REQUIRE(vectors.cols() == 5);
    for (int k = 0; k < 5; ++k) {
      CHECK(values[k] == doctest::Approx(spectrum[k]).epsilon(1e-10));
      CHECK((b * vectors.col(k) - values[k] * vectors.col(k)).norm() < 1e-8);
      CHECK(vectors.col(k).norm() == doctest::Approx(1.0).epsilon(1e-12));
    }
    CHECK(std::abs(vectors.col(0).dot(vectors.col(1))) < 1e-10);
  }
}

TEST_CASE("asking for every eigenpair of a small matrix gives them all, descending") {
  Eigen::MatrixXd b(3, 3);
  b << 2, 0, 0, 0, 5, 0, 0, 0, -1;
  Eigen::VectorXd values;
  Eigen::MatrixXd vectors;
  REQUIRE(top_eigenpairs(b, 3, values, vectors));
  REQUIRE(values.size() == 3);
  CHECK(values[0] == doctest::Approx(5));
  CHECK(values[1] == doctest::Approx(2));
  CHECK(values[2] == doctest::Approx(-1));
  CHECK(std::abs(vectors(1, 0)) == doctest::Approx(1));
}
