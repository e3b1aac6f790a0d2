// Which way the chosen quantity grows on the plot: the fitted direction, the axis labels
// naming it, and the editor's plot showing it.
#include <doctest/doctest.h>

#include <cmath>
#include <limits>

#include "fake_engine.h"
#include "ui/model/quantity_direction.h"
#include "ui_test_harness.h"

using namespace manimo;
using namespace manimo::ui;
using namespace manimo::test;

namespace {
// A 5 x 5 grid over [-1, 1]^2 and `q` evaluated on it.
template <class F>
void grid(std::vector<Vec2d>& at, std::vector<double>& values, F q) {
  at.clear(), values.clear();
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 5; ++j) {
      const Vec2d p{-1 + 0.5 * i, -1 + 0.5 * j};
      at.push_back(p);
      values.push_back(q(p));
    }
}
}  // namespace

TEST_CASE("the direction is the fitted plane's gradient, unit length, with its slope") {
  std::vector<Vec2d> at;
  std::vector<double> q;
  grid(at, q, [](Vec2d p) { return 5 + 2 * p.x; });
  QuantityDirection d = quantity_direction(at, q);
  REQUIRE(d.valid);
  CHECK(d.dx == doctest::Approx(1));
  CHECK(d.dy == doctest::Approx(0).epsilon(1e-9));
  CHECK(d.per_unit == doctest::Approx(2));
  CHECK(d.explained == doctest::Approx(1));

  grid(at, q, [](Vec2d p) { return -3 * p.y + 0.1 * std::sin(7 * p.x); });  // a little noise
  d = quantity_direction(at, q);
  REQUIRE(d.valid);
  CHECK(d.dy == doctest::Approx(-1).epsilon(1e-3));
  CHECK(d.per_unit == doctest::Approx(3).epsilon(0.02));
  CHECK(d.explained > 0.99);
  CHECK(d.explained < 1);

  grid(at, q, [](Vec2d p) { return p.x + p.y; });
  q[3] = std::numeric_limits<double>::quiet_NaN();  // left out, not poisoning the fit
  d = quantity_direction(at, q);
  REQUIRE(d.valid);
  CHECK(d.dx == doctest::Approx(std::sqrt(0.5)));
  CHECK(d.dy == doctest::Approx(std::sqrt(0.5)));
}

TEST_CASE("no direction for a constant quantity, too few points, or points on a line") {
  std::vector<Vec2d> at;
  std::vector<double> q;
  grid(at, q, [](Vec2d) { return 4.0; });
  CHECK_FALSE(quantity_direction(at, q).valid);
  CHECK_FALSE(quantity_direction({{0, 0}, {1, 0}}, {0, 1}).valid);
  CHECK_FALSE(quantity_direction({{0, 0}, {1, 1}, {2, 2}, {3, 3}}, {0, 1, 2, 3}).valid);
  CHECK_FALSE(quantity_direction({}, {}).valid);
}

TEST_CASE("an axis label names the quantity when it grows along that axis") {
  QuantityDirection d;
  d.valid = true, d.dx = 0.2, d.dy = -0.98;
  CHECK(quantity_axis_label("vertical: semantic axis 2", "wrist_peak.x", d, true) ==
        "vertical: semantic axis 2  (wrist_peak.x grows down)");
  CHECK(quantity_axis_label("horizontal: semantic axis 1", "wrist_peak.x", d, false) ==
        "horizontal: semantic axis 1");  // it does not follow this axis
  d.dx = -0.9, d.dy = 0.436;
  CHECK(quantity_axis_label("horizontal: semantic axis 1", "q", d, false) ==
        "horizontal: semantic axis 1  (q grows <-)");
  d.dx = 0.7071, d.dy = 0.7071;  // diagonal: neither axis, the legend's arrow shows it
  CHECK(quantity_axis_label("vertical: semantic axis 2", "q", d, true) ==
        "vertical: semantic axis 2");
  d.valid = false;
  CHECK(quantity_axis_label("vertical: semantic axis 2", "q", d, true) ==
        "vertical: semantic axis 2");
}

TEST_CASE_FIXTURE(FakeEditor, "the plot names the chosen quantity's direction on its axis") {
  SpaceView v;
  v.name = "grabs";
  QuantityColumn height;
  height.name = "wrist_end.y";
  QuantityColumn reach;
  reach.name = "wrist_end.x";
  std::vector<Vec2d> at;
  std::vector<double> unused;
  grid(at, unused, [](Vec2d) { return 0.0; });
  for (size_t i = 0; i < at.size(); ++i) {
    v.points.push_back({at[i].x, at[i].y, PointKind::SourceClip, -1});
    v.point_names.push_back("p" + std::to_string(i));
    height.values.push_back(100 - 20 * at[i].y);  // grows downwards on the plot
    reach.values.push_back(10 * at[i].x + 10 * at[i].y);
  }
  v.quantities = {height, reach};
  state.options.preview_on_open = false;
  editor_add_space(state, v, true);
  settle(state, engine);
  PlotState& plot = active_space(state)->plot;
  REQUIRE(plot.color_mode == ColorMode::Quantity);  // every clip its own label: by quantity
  REQUIRE(plot.quantity == 0);
  CHECK(plot.quantity_direction.valid);
  CHECK(plot.axis_labels[0] == "horizontal: semantic axis 1");
  CHECK(plot.axis_labels[1] == "vertical: semantic axis 2  (wrist_end.y grows down)");
  plot.quantity = 1;  // diagonal: the legend's arrow, no axis names it
  editor_step(state, engine);
  CHECK(plot.quantity_direction.dx == doctest::Approx(std::sqrt(0.5)));
  CHECK(plot.axis_labels[0] == "horizontal: semantic axis 1");
  CHECK(plot.axis_labels[1] == "vertical: semantic axis 2");
  plot.color_mode = ColorMode::Kind;  // no quantity chosen: plain labels, no direction
  editor_step(state, engine);
  CHECK_FALSE(plot.quantity_direction.valid);
}
