// The weight list beside the synthesis marker and the lines to the samples it blends: only
// weights that print as non-zero, the same samples in both.
#include <doctest/doctest.h>

#include "fake_engine.h"
#include "ui/model/blend_list.h"
#include "ui_test_harness.h"

using namespace manimo;
using namespace manimo::ui;
using namespace manimo::test;

TEST_CASE("a weight that prints as 0.00 is neither listed nor drawn; 0.005 prints as 0.01") {
  const std::vector<std::string> names{"a", "b", "c", "d", "e"};
  const std::vector<BlendRow> rows =
      blend_rows({0, 1, 2, 3, 4}, {0.7, 0.2951, 0.0049, 0.0, 0.00501}, names, 5);
  REQUIRE(rows.size() == 3);
  CHECK(rows[0].point == 0);
  CHECK(rows[0].text == "0.70  a");
  CHECK(rows[1].point == 1);
  CHECK(rows[1].text == "0.30  b");
  CHECK(rows[2].point == 4);
  CHECK(rows[2].text == "0.01  e");
  CHECK(rows[2].weight == doctest::Approx(0.00501));
}

TEST_CASE("neighbours outside the space are left out, unnamed ones show their index") {
  const std::vector<BlendRow> rows = blend_rows({-1, 7, 2, 1}, {0.25, 0.25, 0.25, 0.25}, {"a"}, 3);
  REQUIRE(rows.size() == 2);
  CHECK(rows[0].text == "0.25  #2");
  CHECK(rows[1].text == "0.25  #1");
}

TEST_CASE("more rows than lines: the last line says how many more") {
  std::vector<int> n;
  std::vector<double> w;
  for (int i = 0; i < 10; ++i) n.push_back(i), w.push_back(0.1);
  const std::vector<BlendRow> rows = blend_rows(n, w, {}, 10);
  REQUIRE(rows.size() == 10);
  const std::vector<std::string> lines = blend_list_lines(rows, 8);
  REQUIRE(lines.size() == 8);
  CHECK(lines[6] == "0.10  #6");
  CHECK(lines[7] == "+ 3 more");
  CHECK(blend_list_lines(rows, 10).back() == "0.10  #9");
}

TEST_CASE_FIXTURE(FakeEditor, "the editor lists and draws lines to the same contributing samples") {
  SpaceView v;
  v.name = "walks";
  v.frames = 20;
  const double xy[4][2] = {{-1, -1}, {1, -1}, {0, 1}, {0, 0}};
  for (int i = 0; i < 4; ++i) {
    v.points.push_back({xy[i][0], xy[i][1], PointKind::SourceClip, -1});
    v.point_names.push_back("clip" + std::to_string(i));
  }
  state.options.preview_on_open = false;
  editor_add_space(state, v, true);
  settle(state, engine);
  // Four neighbours; the third weighs 0.004 (a near tie with the fourth, which weighs 0).
  fake.neighbors = {3, 0, 1, 2};
  fake.weights = {0.7, 0.296, 0.004, 0.0};
  click(state, engine, screen_of(state, {0.1, -0.1}), ImGuiMouseButton_Left);
  REQUIRE(state.synth.active);
  editor_step(state, engine);
  const PlotState& plot = active_space(state)->plot;
  CHECK(plot.blend_list == std::vector<std::string>{"0.70  clip3", "0.30  clip0"});
  REQUIRE(plot.blend.size() == 2);
  CHECK(plot.blend[0].point == 3);
  CHECK(plot.blend[1].point == 0);
}
