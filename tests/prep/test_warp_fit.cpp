// The smooth time warp fitted to a DTW alignment (core/prep/warp_fit.h): strictly
// increasing, slope-limited, pinned ends, close to the alignment.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>

#include "core/prep/warp_fit.h"

using namespace manimo;

namespace {
std::vector<double> steps_of(const std::vector<double>& w) {
  std::vector<double> s;
  for (size_t i = 1; i < w.size(); ++i) s.push_back(w[i] - w[i - 1]);
  return s;
}
}  // namespace

TEST_CASE("a staircase alignment becomes a smooth, slope-limited, strictly increasing warp") {
  // The DTW pattern seen on real walks: hold a source frame for 3 output frames, then jump.
  std::vector<double> stairs;
  for (int i = 0; i < 34; ++i) stairs.push_back(3.0 * std::floor(i / 3.0) * 30.0 / 33.0);
  stairs.back() = 30.0;
  const std::vector<double> w = fit_smooth_warp(stairs);
  REQUIRE(w.size() == stairs.size());
  CHECK(w.front() == doctest::Approx(stairs.front()));
  CHECK(w.back() == doctest::Approx(stairs.back()));
  const double mean = (w.back() - w.front()) / (w.size() - 1);
  for (double s : steps_of(w)) {
    CHECK(s >= 0.7 * mean - 1e-9);
    CHECK(s <= 1.4 * mean + 1e-9);
  }
  double worst = 0;
  for (size_t i = 0; i < w.size(); ++i) worst = std::max(worst, std::abs(w[i] - stairs[i]));
  CHECK(worst < 2.5);  // keeps the alignment's timing to within the staircase's own steps
}

TEST_CASE("a uniform alignment is kept") {
  std::vector<double> line;
  for (int i = 0; i < 20; ++i) line.push_back(5.0 + 1.3 * i);
  const std::vector<double> w = fit_smooth_warp(line);
  for (size_t i = 0; i < line.size(); ++i) CHECK(w[i] == doctest::Approx(line[i]).epsilon(1e-6));
}

TEST_CASE("a faster middle section is followed within the rate limits") {
  // Rate 0.5 for the first half, 1.5 for the second (mean 1): the limits cut both.
  std::vector<double> a{0};
  for (int i = 1; i < 41; ++i) a.push_back(a.back() + (i <= 20 ? 0.5 : 1.5));
  WarpFitOptions o;
  o.smoothness = 1.0;
  const std::vector<double> w = fit_smooth_warp(a, o);
  const std::vector<double> s = steps_of(w);
  CHECK(*std::min_element(s.begin(), s.end()) >= 0.7 - 1e-9);
  CHECK(*std::max_element(s.begin(), s.end()) <= 1.4 + 1e-9);
  CHECK(s.front() < s.back());  // still slow first, fast later
}

TEST_CASE("a loop's rate is smooth across the seam") {
  std::vector<double> a{0};
  for (int i = 1; i < 33; ++i) a.push_back(a.back() + (i < 4 || i > 29 ? 1.35 : 0.95));
  WarpFitOptions loop, open;
  loop.loop = true;
  const std::vector<double> sl = steps_of(fit_smooth_warp(a, loop));
  const std::vector<double> so = steps_of(fit_smooth_warp(a, open));
  CHECK(std::abs(sl.front() - sl.back()) <= std::abs(so.front() - so.back()) + 1e-9);
}

TEST_CASE("degenerate alignments are returned unchanged") {
  CHECK(fit_smooth_warp({}).empty());
  CHECK(fit_smooth_warp({0.0, 4.0}) == std::vector<double>{0.0, 4.0});
  CHECK(fit_smooth_warp({2.0, 2.0, 2.0}) == std::vector<double>{2.0, 2.0, 2.0});
}

TEST_CASE("the matrix-free fit of long warps finds the dense fit's minimiser") {
  // Staircases, open and looping, fitted both ways (dense_frames 0 forces the matrix-free form).
  for (bool loop : {false, true}) {
    CAPTURE(loop);
    std::vector<double> stairs;
    for (int i = 0; i < 120; ++i) stairs.push_back(3.0 * std::floor(i / 3.0) * 110.0 / 119.0);
    stairs.back() = 110.0;
    WarpFitOptions dense, free;
    dense.loop = free.loop = loop;
    dense.iterations = free.iterations = 3000;  // both converged, so they must agree
    free.dense_frames = 0;
    const std::vector<double> a = fit_smooth_warp(stairs, dense);
    const std::vector<double> b = fit_smooth_warp(stairs, free);
    REQUIRE(a.size() == b.size());
    double worst = 0;
    for (size_t i = 0; i < a.size(); ++i) worst = std::max(worst, std::abs(a[i] - b[i]));
    CHECK(worst < 1e-6);
  }
  // 10,000 frames (a space's longest clips): fitted, strictly increasing, within the limits.
  std::vector<double> long_stairs;
  for (int i = 0; i < 10000; ++i) long_stairs.push_back(2.0 * std::floor(i / 2.0) * 0.5);
  const std::vector<double> w = fit_smooth_warp(long_stairs);
  REQUIRE(w.size() == long_stairs.size());
  const double mean = (w.back() - w.front()) / (w.size() - 1);
  for (double s : steps_of(w)) {
    CHECK(s >= 0.7 * mean - 1e-9);
    CHECK(s <= 1.4 * mean + 1e-9);
  }
}
