// The plot transform: space <-> screen, pan, zoom about the cursor, fit, hit-testing, ticks.
#include <doctest/doctest.h>

#include <cmath>

#include "test_support.h"
#include "ui/model/plot_view.h"

using namespace manimo::ui;

namespace {
const ScreenRect kRect{100, 50, 500, 350};  // 400 x 300 px, centre (300, 200)
}

TEST_CASE("space_to_screen puts the view centre at the rectangle centre, y up") {
  PlotView v{{2, 3}, 50};
  Vec2d c = space_to_screen(v, kRect, {2, 3});
  CHECK(c.x == doctest::Approx(300));
  CHECK(c.y == doctest::Approx(200));
  Vec2d p = space_to_screen(v, kRect, {3, 4});  // one unit right and up = 50 px right, 50 px up
  CHECK(p.x == doctest::Approx(350));
  CHECK(p.y == doctest::Approx(150));
}

TEST_CASE("screen_to_space inverts space_to_screen") {
  PlotView v{{-1.25, 0.5}, 37.5};
  for (double x : {-3.0, 0.0, 2.5})
    for (double y : {-1.0, 0.25, 7.0}) {
      Vec2d s = space_to_screen(v, kRect, {x, y});
      Vec2d b = screen_to_space(v, kRect, s);
      CHECK(b.x == doctest::Approx(x).epsilon(1e-12));
      CHECK(b.y == doctest::Approx(y).epsilon(1e-12));
    }
}

TEST_CASE("zoom keeps the space point under the cursor fixed") {
  PlotView v{{0, 0}, 100};
  const Vec2d cursor{420, 90};
  const Vec2d before = screen_to_space(v, kRect, cursor);
  plot_zoom_at(v, kRect, cursor, 1.5);
  CHECK(v.pixels_per_unit == doctest::Approx(150));
  const Vec2d after = screen_to_space(v, kRect, cursor);
  CHECK(after.x == doctest::Approx(before.x).epsilon(1e-12));
  CHECK(after.y == doctest::Approx(before.y).epsilon(1e-12));
  // Independent expectation: before = ((420-300)/100, -(90-200)/100) = (1.2, 1.1).
  CHECK(before.x == doctest::Approx(1.2));
  CHECK(before.y == doctest::Approx(1.1));
  plot_zoom_at(v, kRect, cursor, 0.0);  // ignored
  plot_zoom_at(v, kRect, cursor, NAN);  // ignored
  CHECK(v.pixels_per_unit == doctest::Approx(150));
}

TEST_CASE("pan moves content with the mouse") {
  PlotView v{{0, 0}, 100};
  plot_pan_pixels(v, 50, -20);  // drag right 50 px, up 20 px
  // The point that was at the centre is now 50 px right and 20 px up of it.
  Vec2d s = space_to_screen(v, kRect, {0, 0});
  CHECK(s.x == doctest::Approx(350));
  CHECK(s.y == doctest::Approx(180));
}

TEST_CASE("fit shows every point inside the margins") {
  std::vector<Vec2d> pts{{-2, -1}, {4, 1}, {0, 0.5}};
  PlotView v = plot_fit(pts, kRect, 20);
  // span x = 6 over 360 px -> 60 px/unit; span y = 2 over 260 px -> 130: x limits.
  CHECK(v.pixels_per_unit == doctest::Approx(60));
  CHECK(v.center.x == doctest::Approx(1));
  CHECK(v.center.y == doctest::Approx(0));
  for (const Vec2d& p : pts) {
    Vec2d s = space_to_screen(v, kRect, p);
    CHECK(s.x >= kRect.x0 + 20 - 1e-9);
    CHECK(s.x <= kRect.x1 - 20 + 1e-9);
    CHECK(s.y >= kRect.y0 + 20 - 1e-9);
    CHECK(s.y <= kRect.y1 - 20 + 1e-9);
  }
  PlotView empty = plot_fit({}, kRect);
  CHECK(empty.pixels_per_unit > 0);
  PlotView one = plot_fit({{5, 5}}, kRect, 20);
  CHECK(one.center.x == doctest::Approx(5));
  CHECK(one.pixels_per_unit == doctest::Approx(260));
  PlotView with_nan = plot_fit({{NAN, 1}, {1, 1}, {3, 1}}, kRect, 20);
  CHECK(with_nan.center.x == doctest::Approx(2));
}

TEST_CASE("hit test returns the nearest point within the radius") {
  PlotView v{{0, 0}, 100};
  std::vector<Vec2d> pts{{0, 0}, {0.1, 0}, {1, 1}};
  CHECK(plot_hit_test(pts, v, kRect, {304, 200}, 8) == 0);  // 4 px from 0, 6 px from 1
  CHECK(plot_hit_test(pts, v, kRect, {307, 200}, 8) == 1);  // 7 from 0, 3 from 1
  CHECK(plot_hit_test(pts, v, kRect, {400, 100}, 8) == 2);
  CHECK(plot_hit_test(pts, v, kRect, {350, 150}, 8) == -1);
}

TEST_CASE("visible range and nice ticks") {
  PlotView v{{0, 0}, 100};
  SpaceRange r = plot_visible_range(v, kRect);
  CHECK(r.x0 == doctest::Approx(-2));
  CHECK(r.x1 == doctest::Approx(2));
  CHECK(r.y0 == doctest::Approx(-1.5));
  CHECK(r.y1 == doctest::Approx(1.5));
  std::vector<double> t = plot_ticks(-2, 2, 4);
  REQUIRE(t.size() == 5);
  CHECK(t[0] == doctest::Approx(-2));
  CHECK(t[2] == 0.0);
  CHECK(t[4] == doctest::Approx(2));
  std::vector<double> t2 = plot_ticks(0.013, 0.087, 6);  // raw step 0.0123 -> 0.02
  REQUIRE(t2.size() == 4);
  CHECK(t2[0] == doctest::Approx(0.02));
  CHECK(t2[3] == doctest::Approx(0.08));
  CHECK(plot_ticks(1, 1).empty());
}

TEST_CASE("ticks far from the origin at a deep zoom end promptly with a bounded count") {
  // Zoom out to the minimum, pan far away, zoom back in: the tick step is then far below
  // the spacing of doubles at the visible coordinates.
  PlotView v{{0, 0}, 100};
  plot_zoom_at(v, kRect, {200, 150}, 1e-12);
  for (int i = 0; i < 100; ++i) plot_pan_pixels(v, -1e9, 0);  // 1e15 units a drag
  plot_zoom_at(v, kRect, {200, 150}, 1e7);  // 10 px a unit: a few doubles across at 1e17
  const SpaceRange r = plot_visible_range(v, kRect);
  REQUIRE(std::abs(r.x0) > 1e16);
  const std::vector<double> tx = plot_ticks(r.x0, r.x1, 6);
  const std::vector<double> ty = plot_ticks(r.y0, r.y1, 6);
  // One ulp apart at 1e20 (16384): the 1-2-5 step (5000) cannot move a double there.
  const std::vector<double> t_ulp = plot_ticks(1e20, std::nextafter(1e20, 2e20), 6);
  CHECK(tx.size() <= 26);
  CHECK(ty.size() <= 26);
  CHECK(t_ulp.empty());
  // Where doubles are dense enough the ticks are still the nice ones.
  const std::vector<double> near = plot_ticks(1e6, 1e6 + 4, 4);
  REQUIRE(near.size() == 5);
  CHECK(near[0] == 1e6);
  CHECK(near[4] == 1e6 + 4);
}

TEST_CASE("the legend goes to the corner that hides the fewest points") {
  const ScreenRect plot{0, 0, 400, 300};
  // Points crowd the top-left corner: the legend moves to the bottom-left.
  std::vector<Vec2d> pts;
  for (int i = 0; i < 20; ++i) pts.push_back({20.0 + i, 40.0 + i});
  pts.push_back({380, 40});  // one in the top-right
  const ScreenRect r = plot_legend_rect(pts, plot, 120, 60);
  CHECK(r.x0 == 6);
  CHECK(r.y1 == doctest::Approx(300 - 6 - 32));
  CHECK(r.width() == 120);
  CHECK(r.height() == 60);
  for (const Vec2d& p : pts) CHECK_FALSE(r.contains(p));
  // Nothing in the way: top-left, below the top edge's label.
  const ScreenRect empty = plot_legend_rect({}, plot, 120, 60);
  CHECK(empty.x0 == 6);
  CHECK(empty.y0 == 6 + 16);
}

TEST_CASE("a source clip under the legend counts for many dense samples") {
  const ScreenRect plot{0, 0, 400, 300};
  // Top-left: one source clip; bottom-left: three dense samples; each right corner: two.
  const std::vector<Vec2d> pts = {{30, 40},  {30, 240}, {40, 240},  {50, 240},
                                  {300, 40}, {310, 40}, {300, 240}, {310, 240}};
  const ScreenRect by_count = plot_legend_rect(pts, plot, 120, 60);
  CHECK(by_count.contains({30, 40}));  // counted alike, the single point is hidden
  std::vector<double> weights(pts.size(), 1.0);
  weights[0] = 25;
  const ScreenRect weighted = plot_legend_rect(pts, plot, 120, 60, 6, weights);
  CHECK_FALSE(weighted.contains({30, 40}));
  CHECK(weighted.x0 == 400 - 6 - 120);  // top-right: two dense samples hidden, the fewest
  CHECK(weighted.y0 == 6 + 16);
}
