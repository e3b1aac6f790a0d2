// The plot's influence radii through the k-d tree against the pairwise scan they replace:
// random clouds (with duplicates, ties on a grid, non-finite points) and the shipped demo
// spaces, compared with == (the same numbers, not merely close ones).
#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <random>

#include "core/embed/influence_radii.h"
#include "core/space/space_file.h"
#include "influence_reference.h"
#include "test_support.h"

using namespace manimo;
using manimo::test::count_different;
using manimo::test::influence_radii_brute_force;

namespace {
using Pairs = std::vector<std::pair<double, double>>;

Eigen::MatrixXd to_matrix(const Pairs& p) {
  Eigen::MatrixXd m(static_cast<Eigen::Index>(p.size()), 2);
  for (size_t i = 0; i < p.size(); ++i)
    m.row(static_cast<Eigen::Index>(i)) << p[i].first, p[i].second;
  return m;
}
}  // namespace

TEST_CASE("influence radii: small cases worked by hand") {
  CHECK(influence_radii(Eigen::MatrixXd(0, 2)).empty());
  const std::vector<double> one = influence_radii(to_matrix({{3, 4}}));
  REQUIRE(one.size() == 1);
  CHECK(one[0] == 0);  // a lone point has no neighbour
  // A 3-4-5 triangle plus a far point: radii are half the nearest distances.
  const std::vector<double> r = influence_radii(to_matrix({{0, 0}, {3, 0}, {0, 4}, {100, 0}}));
  REQUIRE(r.size() == 4);
  CHECK(r[0] == 1.5);
  CHECK(r[1] == 1.5);
  CHECK(r[2] == 2.0);
  CHECK(r[3] == 48.5);
  // An exact duplicate has radius 0, and so does the point it duplicates.
  const std::vector<double> d = influence_radii(to_matrix({{1, 1}, {1, 1}, {2, 1}}));
  CHECK(d[0] == 0);
  CHECK(d[1] == 0);
  CHECK(d[2] == 0.5);
  // A non-finite point gets 0 and is nobody's neighbour.
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const std::vector<double> f = influence_radii(to_matrix({{0, 0}, {nan, 0}, {0, 0.5}, {inf, 1}}));
  CHECK(f[0] == 0.25);
  CHECK(f[1] == 0);
  CHECK(f[2] == 0.25);
  CHECK(f[3] == 0);
}

TEST_CASE("influence radii equal the pairwise scan on random clouds") {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> g(0, 1);
  std::uniform_real_distribution<double> u(-50, 50);
  for (int trial = 0; trial < 12; ++trial) {
    CAPTURE(trial);
    const int n = 2 + trial * 137;
    Pairs p;
    for (int i = 0; i < n; ++i) {
      if (trial % 3 == 0)
        p.push_back({g(rng), g(rng)});
      else if (trial % 3 == 1)
        p.push_back({u(rng) * 1e-3, u(rng) * 1e3});  // very unequal axes
      else
        p.push_back({std::round(u(rng) / 5) * 0.1, std::round(u(rng) / 5) * 0.1});  // a grid:
      // ties between many equal distances and exact duplicates
    }
    if (trial % 4 == 3) {  // a few points the scan ignores
      p[1].first = std::numeric_limits<double>::quiet_NaN();
      p[n / 2].second = std::numeric_limits<double>::infinity();
    }
    const std::vector<double> want = influence_radii_brute_force(p);
    const std::vector<double> got = influence_radii(to_matrix(p));
    CHECK(count_different(got, want) == 0);
  }
}

TEST_CASE("influence radii equal the pairwise scan on the shipped demo spaces") {
  for (const std::string name : {"grab", "walk", "step_over"}) {
    CAPTURE(name);
    const Result<Space> space =
        load_space(test::source_dir() + "/assets/demo/spaces/" + name + ".space");
    REQUIRE_MESSAGE(space.ok(), space.error());
    const Eigen::MatrixXd& c = space->coords;
    REQUIRE(c.rows() > 100);
    // The plot's (x, y): the first two dimensions, y = 0 for a 1-D space.
    Pairs p;
    for (Eigen::Index i = 0; i < c.rows(); ++i)
      p.push_back({c(i, 0), c.cols() > 1 ? c(i, 1) : 0.0});
    const std::vector<double> want = influence_radii_brute_force(p);
    const std::vector<double> got = influence_radii(to_matrix(p));
    CHECK(count_different(got, want) == 0);
    int positive = 0;
    for (double r : got) positive += r > 0;
    CHECK(positive > c.rows() / 2);  // not a vacuous comparison of zeros
    MESSAGE(name << ": " << c.rows() << " samples compared");
  }
}
