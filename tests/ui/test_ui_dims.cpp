// Spaces with d > 2 dimensions in the editor: the plotted axes are chosen with two
// selectors, clicks synthesise at a full d-D point whose hidden coordinates come from the
// sample nearest in the projection, and hit testing, Fit, drag and pins follow the
// projection. Driven headlessly with a fake engine that records the full points it gets,
// and once on a real 3-D space built by `manimo build --dims 3`.
#include <doctest/doctest.h>
#include <imgui_internal.h>

#include <cmath>
#include <filesystem>
#include <limits>

#include "fake_engine.h"
#include "test_support.h"
#include "ui/actions/editor_actions.h"
#include "ui/engine/engine_core.h"
#include "ui/panels/plot_panel.h"
#include "ui_test_harness.h"

using namespace manimo;
using namespace manimo::ui;
using namespace manimo::test;

namespace {

// Six points in 3-D (3 source clips, 3 dense samples). In the (axis 1, axis 3) projection
// sample 3 sits at (-0.5, -1.5), where nothing is in the (axis 1, axis 2) projection.
const double kXyz[6][3] = {{-1, -1, 0.5},     {1, -1, -0.5},  {0, 1, 2.0},
                           {-0.5, 0.1, -1.5}, {0.5, 0.25, 1}, {0, -0.5, 3}};

SpaceView three_d_space(const std::string& name = "grabs3") {
  SpaceView v;
  v.name = name;
  v.frames = 20;
  v.dims = 3;
  for (int i = 0; i < 6; ++i) {
    v.points.push_back(
        {kXyz[i][0], kXyz[i][1], i < 3 ? PointKind::SourceClip : PointKind::DenseSample, -1});
    v.point_names.push_back(i < 3 ? "clip" + std::to_string(i) : "sample" + std::to_string(i));
    for (int a = 0; a < 3; ++a) v.coords.push_back(kXyz[i][a]);
  }
  return v;
}

SpaceView two_d_space() {
  SpaceView v;
  v.name = "flat";
  v.frames = 20;
  const double xy[4][2] = {{-1, -1}, {1, -1}, {0, 1}, {0.2, 0}};
  for (int i = 0; i < 4; ++i) {
    v.points.push_back(
        {xy[i][0], xy[i][1], i < 3 ? PointKind::SourceClip : PointKind::DenseSample, -1});
    v.point_names.push_back("p" + std::to_string(i));
  }
  return v;
}

// The plot position ImGui reports for a mouse at `screen` (it floors to whole pixels).
Vec2d clicked_position(const EditorState& state, Vec2d screen) {
  const LoadedSpace* s = active_space(state);
  return screen_to_space(s->plot.view, s->plot.last_rect,
                         {std::floor(screen.x), std::floor(screen.y)});
}

void check_point(const std::vector<double>& got, const std::vector<double>& want) {
  REQUIRE(got.size() == want.size());
  for (size_t i = 0; i < got.size(); ++i) CHECK(got[i] == doctest::Approx(want[i]).epsilon(1e-12));
}

// Where the combo `label` of the "Semantic space" window is on screen, found by hovering
// over the window's rows above the plot (ImGui keeps no item rectangles between frames).
// {-1, -1} when the window has no such widget this frame.
Vec2d find_combo(EditorState& state, const Engine& engine, const char* label) {
  ImGuiWindow* window = ImGui::FindWindowByName("Semantic space");
  REQUIRE(window != nullptr);
  const ImGuiID id = ImHashStr(label, 0, window->ID);
  const double y1 = active_space(state)->plot.last_rect.y0;
  for (double y = window->Pos.y + 2; y < y1; y += 4)
    for (double x = window->Pos.x + 4; x < window->Pos.x + window->Size.x; x += 8) {
      mouse_at(x, y);
      editor_step(state, engine);
      if (GImGui->HoveredId == id) return {x, y};
    }
  return {-1, -1};
}

// Opens the combo at `at` and clicks its `item`-th entry (0-based).
void choose_in_combo(EditorState& state, const Engine& engine, Vec2d at, int item) {
  click(state, engine, at, ImGuiMouseButton_Left);
  editor_step(state, engine);
  REQUIRE(!GImGui->OpenPopupStack.empty());
  ImGuiWindow* popup = GImGui->OpenPopupStack.back().Window;
  REQUIRE(popup != nullptr);
  // The entries top to bottom: the item-th distinct widget under the mouse.
  ImGuiID last = 0;
  int seen = -1;
  const double x = popup->Pos.x + 0.5 * popup->Size.x;
  for (double y = popup->Pos.y + 1; y < popup->Pos.y + popup->Size.y; y += 2) {
    mouse_at(x, y);
    editor_step(state, engine);
    const ImGuiID id = GImGui->HoveredId;
    if (id != 0 && id != last) ++seen, last = id;
    if (seen == item) {
      click(state, engine, {x, y}, ImGuiMouseButton_Left);
      return;
    }
  }
  FAIL("the combo has no entry " << item);
}

}  // namespace

TEST_CASE_FIXTURE(
    FakeEditor,
    "the axis selectors are real widgets: choosing axis 3 as vertical shows (axis 1, axis 3); a "
    "2-D space has none") {
  state.options.preview_on_open = false;
  editor_add_space(state, three_d_space(), true);
  settle(state, engine);
  const Vec2d vertical = find_combo(state, engine, "vertical");
  REQUIRE(vertical.x >= 0);
  choose_in_combo(state, engine, vertical, 2);
  CHECK(active_space(state)->plot.axes == PlotAxes{0, 2});
  // Horizontal "axis 3" too: the selectors swap rather than show one axis twice.
  const Vec2d horizontal = find_combo(state, engine, "horizontal");
  REQUIRE(horizontal.x >= 0);
  choose_in_combo(state, engine, horizontal, 2);
  CHECK(active_space(state)->plot.axes == PlotAxes{2, 0});
  CHECK(fake.synth_points().empty());  // choosing axes synthesises nothing

  EditorState flat;
  flat.options.preview_on_open = false;
  editor_add_space(flat, two_d_space(), true);
  settle(flat, engine);
  CHECK(find_combo(flat, engine, "vertical").x < 0);
  CHECK(find_combo(flat, engine, "horizontal").x < 0);
}

TEST_CASE("axis selection stays valid and distinct; 1-D and 2-D keep axes {0, 1}") {
  CHECK(plot_axes_with({0, 1}, false, 2, 3) == PlotAxes{2, 1});
  CHECK(plot_axes_with({0, 1}, true, 2, 3) == PlotAxes{0, 2});
  // Choosing the axis the other selector shows swaps them.
  CHECK(plot_axes_with({0, 1}, true, 0, 3) == PlotAxes{1, 0});
  CHECK(plot_axes_with({2, 1}, false, 1, 3) == PlotAxes{1, 2});
  CHECK(plot_axes_with({0, 1}, false, 3, 3) == PlotAxes{0, 1});  // no axis 4
  CHECK(plot_axes_valid({0, 0}, 3) == PlotAxes{0, 1});
  CHECK(plot_axes_valid({4, 1}, 5) == PlotAxes{4, 1});
  CHECK(plot_axes_valid({2, 0}, 2) == PlotAxes{0, 1});
  CHECK(plot_axis_name(0) == "axis 1");
  CHECK(coordinates_text({0.25, -1.5, 3}) == "(0.25, -1.5, 3)");
  CHECK(plot_axes_selectable(three_d_space()));
  CHECK_FALSE(plot_axes_selectable(two_d_space()));
  CHECK(space_dims(two_d_space()) == 2);
}

TEST_CASE(
    "a plot position's full point: plotted coordinates kept, hidden ones from the nearest sample "
    "in the projection") {
  const SpaceView v = three_d_space();
  // Axes (1, 2): (0.45, 0.9) is nearest to clip 2 at (0, 1) -> axis 3 = 2.
  check_point(space_point_at(v, {0, 1}, {0.45, 0.9}), {0.45, 0.9, 2.0});
  // Axes (1, 3): (0.45, 1.1) is nearest to sample 4 at (0.5, 1) -> axis 2 = 0.25.
  CHECK(plot_nearest_in_projection(v, {0, 2}, {0.45, 1.1}) == 4);
  check_point(space_point_at(v, {0, 2}, {0.45, 1.1}), {0.45, 0.25, 1.1});
  // Axes (3, 2), horizontal axis 3: (-1.4, 0) is nearest to sample 3 at (-1.5, 0.1).
  check_point(space_point_at(v, {2, 1}, {-1.4, 0.0}), {-0.5, 0.0, -1.4});
  // 2-D and 1-D spaces: the plot position itself (1-D ignores y).
  check_point(space_point_at(two_d_space(), {0, 1}, {0.3, -0.2}), {0.3, -0.2});
  SpaceView line;
  line.dims = 1;
  line.points = {{-1, 0}, {2, 0}};
  line.point_names = {"a", "b"};
  line.coords = {-1, 2};
  check_point(space_point_at(line, {0, 1}, {0.7, 5}), {0.7});
  // Plotted positions follow the axes.
  const std::vector<Vec2d> p = plot_positions(v, {2, 0});
  CHECK(p[5].x == 3.0);
  CHECK(p[5].y == 0.0);
}

TEST_CASE_FIXTURE(
    FakeEditor,
    "3-D space: the selectors show, a click sends the full point, switching axes moves the "
    "marker") {
  state.options.preview_on_open = false;
  editor_add_space(state, three_d_space(), true);
  settle(state, engine);
  CHECK(active_space(state)->plot.axis_selectors_shown);

  // Default axes (1, 2): a click near clip 2 takes clip 2's axis 3.
  Vec2d screen = screen_of(state, {0.1, 0.9});
  Vec2d at = clicked_position(state, screen);
  click(state, engine, screen, ImGuiMouseButton_Left);
  REQUIRE(fake.synth_points().size() == 1);
  check_point(fake.synth_points()[0], {at.x, at.y, 2.0});
  CHECK(state.log.lines.back() ==
        "synthesize point=" + log_number(at.x) + "," + log_number(at.y) + ",2 k=4");

  // Show axes (1, 3): Fit refits to the new projection's extent.
  editor_set_plot_axes(state, {0, 2});
  // The marker moves to the point's place in the projection: (axis 1, axis 3).
  CHECK(state.synth.at.x == doctest::Approx(at.x));
  CHECK(state.synth.at.y == doctest::Approx(2.0));
  const ScreenRect r = settle(state, engine);
  const PlotView fitted = active_space(state)->plot.view;
  CHECK(fitted.center.x == doctest::Approx(0.0));
  CHECK(fitted.center.y == doctest::Approx(0.75));  // axis 3 spans [-1.5, 3]
  for (int i = 0; i < 6; ++i) CHECK(r.contains(screen_of(state, {kXyz[i][0], kXyz[i][2]})));

  // A click at (u, v) in (axis 1, axis 3) near sample 4: axis 2 is sample 4's 0.25.
  screen = screen_of(state, {0.45, 1.1});
  at = clicked_position(state, screen);
  REQUIRE(plot_nearest_in_projection(active_space(state)->view, {0, 2}, at) == 4);
  click(state, engine, screen, ImGuiMouseButton_Left);
  REQUIRE(fake.synth_points().size() == 2);
  check_point(fake.synth_points()[1], {at.x, 0.25, at.y});
  check_point(state.synth.point, fake.synth_points()[1]);
  CHECK(state.synth.at.x == doctest::Approx(at.x));
  CHECK(state.synth.at.y == doctest::Approx(at.y));

  // Drag towards sample 5 at (0, 3): each frame synthesises with the hidden axis of the
  // sample nearest to the cursor, ending with sample 5's -0.5.
  const Vec2d from = screen_of(state, {0.3, 1.0}), to = screen_of(state, {0.05, 2.9});
  mouse_at(from.x, from.y);
  editor_step(state, engine);
  mouse_button(ImGuiMouseButton_Left, true);
  editor_step(state, engine);
  for (int i = 1; i <= 4; ++i) {
    mouse_at(from.x + (to.x - from.x) * i / 4, from.y + (to.y - from.y) * i / 4);
    editor_step(state, engine);
  }
  mouse_button(ImGuiMouseButton_Left, false);
  editor_step(state, engine);
  REQUIRE(fake.synth_points().size() >= 4);
  const Vec2d end = clicked_position(state, to);
  check_point(fake.synth_points().back(), {end.x, -0.5, end.y});
  CHECK(fake.synth_points()[2][1] == 0.25);  // the drag began near sample 4

  // The status names the full point.
  CHECK(state.messages.status.find("synthesised at (") == 0);
}

TEST_CASE_FIXTURE(FakeEditor,
                  "3-D space: right-click previews the sample nearest in the chosen projection") {
  state.options.preview_on_open = false;
  editor_add_space(state, three_d_space(), true);
  editor_set_plot_axes(state, {2, 0});  // horizontal axis 3, vertical axis 1
  settle(state, engine);
  CHECK(active_space(state)->plot.axes == PlotAxes{2, 0});
  // Sample 3 is at (axis 3, axis 1) = (-1.5, -0.5); a few pixels off still picks it.
  Vec2d s = screen_of(state, {-1.5, -0.5});
  click(state, engine, {s.x + 3, s.y - 2}, ImGuiMouseButton_Right);
  REQUIRE(fake.preview_calls.size() == 1);
  CHECK(fake.preview_calls[0] == 3);
  CHECK(fake.synth_points().empty());
  // Where sample 3 would be in the default projection, (axis 1, axis 2) = (-0.5, 0.1),
  // there is no sample in this one: nothing is previewed.
  s = screen_of(state, {-0.5, 0.1});
  REQUIRE(plot_hit_test(plot_positions(active_space(state)->view, {2, 0}),
                        active_space(state)->plot.view, active_space(state)->plot.last_rect, s,
                        kPickRadiusPx) == -1);
  click(state, engine, s, ImGuiMouseButton_Right);
  CHECK(fake.preview_calls.size() == 1);
  // Back in (axis 1, axis 2), that place is sample 3 again.
  editor_set_plot_axes(state, {0, 1});
  settle(state, engine);
  click(state, engine, screen_of(state, {-0.5, 0.1}), ImGuiMouseButton_Right);
  REQUIRE(fake.preview_calls.size() == 2);
  CHECK(fake.preview_calls[1] == 3);
}

TEST_CASE_FIXTURE(FakeEditor, "3-D space: typed coordinates, pins and exports use the full point") {
  state.options.preview_on_open = false;
  editor_add_space(state, three_d_space(), true);
  settle(state, engine);
  CHECK(state.typed_coords.size() == 3);  // the point panel has one field per axis
  state.typed_coords = {"0.1", "-0.2", "7.5"};
  REQUIRE(editor_synthesize_typed(state, engine));
  check_point(fake.synth_points().back(), {0.1, -0.2, 7.5});
  CHECK(state.synth.at.y == -0.2);
  CHECK(state.log.lines.back() == "synthesize point=0.1,-0.2,7.5 k=4");
  state.typed_coords[1] = "abc";
  CHECK_FALSE(editor_synthesize_typed(state, engine));
  CHECK(state.messages.errors.back() ==
        "coordinates: type 3 numbers, one per axis (axis 2 is not a number)");
  CHECK(fake.synth_points().size() == 1);

  editor_pin_current(state);
  LoadedSpace& sp = *active_space(state);
  REQUIRE(sp.pins.size() == 1);
  check_point(sp.pins[0].coords, {0.1, -0.2, 7.5});
  editor_set_plot_axes(state, {1, 2});
  CHECK(state.synth.at.x == -0.2);
  CHECK(state.synth.at.y == 7.5);
  REQUIRE(editor_synthesize_pin(state, engine, sp.pins[0]));
  check_point(fake.synth_points().back(), {0.1, -0.2, 7.5});
  const std::string dir = temp_dir("ui_dims");
  CHECK(editor_export_pinned(state, engine, dir) == 1);
  check_point(fake.synth_points().back(), {0.1, -0.2, 7.5});
  // Grid export over the source clips' box in the projection (axis 2, axis 3), each at
  // its full point: a 1 x 2 grid's ends are (-1, -0.5) and (1, 2) in that projection.
  const std::vector<Vec2d> g = export_grid_points(sp.view, 1, 2, sp.plot.axes);
  REQUIRE(g.size() == 2);
  CHECK(g[0].x == doctest::Approx(-1));
  CHECK(g[1].x == doctest::Approx(1));
  CHECK(g[0].y == doctest::Approx(0.75));
  CHECK(editor_export_grid(state, engine, dir, 1, 2) == 2);
  check_point(fake.synth_points().back(), space_point_at(sp.view, {1, 2}, g[1]));
  // Nearest to (1, 0.75) in (axis 2, axis 3) is sample 4 at (0.25, 1): axis 1 = 0.5.
  CHECK(fake.synth_points().back()[0] == 0.5);

  // Pins keep their full point through pins.json.
  PinStore store;
  pin_store_set(store, {"/s/a.space", 10, 0xabc}, sp.pins);
  Result<PinStore> back = pin_store_from_json(pin_store_to_json(store), "pins.json");
  REQUIRE(back.ok());
  REQUIRE(back->spaces.size() == 1);
  CHECK(back->spaces[0].pins == sp.pins);
  Result<PinStore> bad = pin_store_from_json(
      R"({"version":1,"spaces":[{"path":"/a","size_bytes":1,"fnv1a64":"0000000000000001",)"
      R"("pins":[{"name":"p","x":0,"y":0,"coords":[1,"two"]}]}]})",
      "pins.json");
  REQUIRE_FALSE(bad.ok());
  CHECK(bad.error() ==
        "pins.json: spaces[0].pins[0]: 'coords' is not an array of numbers; saved pins ignored");

  // Switching away and back resynthesises the full point.
  editor_add_space(state, three_d_space("other"), false);
  editor_set_active_space(state, engine, 1);
  editor_set_active_space(state, engine, 0);
  check_point(fake.synth_points().back(), {0.1, -0.2, 7.5});
}

TEST_CASE_FIXTURE(
    FakeEditor,
    "2-D spaces have no axis selectors and synthesise at the plot point; 1-D ignores y") {
  state.options.preview_on_open = false;
  editor_add_space(state, two_d_space(), true);
  settle(state, engine);
  CHECK_FALSE(active_space(state)->plot.axis_selectors_shown);
  CHECK(state.typed_coords.empty());
  editor_set_plot_axes(state, {1, 0});  // not for a 2-D space
  CHECK(active_space(state)->plot.axes == PlotAxes{0, 1});
  const Vec2d screen = screen_of(state, {0.3, -0.2});
  const Vec2d at = clicked_position(state, screen);
  click(state, engine, screen, ImGuiMouseButton_Left);
  REQUIRE(fake.synth_points().size() == 1);
  check_point(fake.synth_points()[0], {at.x, at.y});
  CHECK(state.log.lines.back() ==
        "synthesize x=" + log_number(at.x) + " y=" + log_number(at.y) + " k=4");

  // A 1-D space (full coordinates, d = 1): the engine gets x alone.
  SpaceView line;
  line.name = "line";
  line.frames = 20;
  line.dims = 1;
  line.points = {{-1, 0, PointKind::SourceClip, -1}, {2, 0, PointKind::SourceClip, -1}};
  line.point_names = {"a", "b"};
  line.coords = {-1, 2};
  editor_add_space(state, line, true);
  settle(state, engine);
  CHECK_FALSE(active_space(state)->plot.axis_selectors_shown);
  const Vec2d s1 = screen_of(state, {0.5, 0.01});
  const Vec2d at1 = clicked_position(state, s1);
  click(state, engine, s1, ImGuiMouseButton_Left);
  REQUIRE(fake.synth_points().size() == 2);
  check_point(fake.synth_points()[1], {at1.x});
}

TEST_CASE(
    "a real 3-D space (manimo build --dims 3): clicks in (axis 1, axis 3) synthesise near the "
    "data") {
  const std::string dir = temp_dir("ui_dims_real");
  const std::string file = dir + "/grab3.space";
  const RunResult built = run_manimo(
      "build " + source_dir() + "/assets/demo/grab --dims 3 --cycle none --samples 200 -o " + file);
  REQUIRE_MESSAGE(built.exit_code == 0, built.err);
  Engine engine = make_core_engine();
  Result<SpaceView> opened = engine.open_space(file);
  REQUIRE_MESSAGE(opened.ok(), (opened.ok() ? "" : opened.error()));
  const SpaceView& v = *opened;
  REQUIRE(v.dims == 3);
  REQUIRE(v.coords.size() == 3 * v.points.size());
  for (size_t i = 0; i < v.points.size(); ++i) {
    CHECK(v.points[i].x == v.coords[3 * i]);
    CHECK(v.points[i].y == v.coords[3 * i + 1]);
  }

  HeadlessImGui imgui;
  EditorState state;
  state.options.preview_on_open = false;
  editor_add_space(state, v, true);
  settle(state, engine);
  REQUIRE(active_space(state)->plot.axis_selectors_shown);
  editor_set_plot_axes(state, {0, 2});
  settle(state, engine);

  // Halfway between the first two source clips in (axis 1, axis 3).
  const Vec2d mid{0.5 * (v.coords[0] + v.coords[3]), 0.5 * (v.coords[2] + v.coords[5])};
  const Vec2d screen = screen_of(state, mid);
  const Vec2d at = clicked_position(state, screen);
  // The nearest sample in that projection, found here by brute force.
  int nearest = -1;
  double best = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < v.points.size(); ++i) {
    const double d = std::hypot(v.coords[3 * i] - at.x, v.coords[3 * i + 2] - at.y);
    if (d < best) best = d, nearest = static_cast<int>(i);
  }
  click(state, engine, screen, ImGuiMouseButton_Left);
  REQUIRE(state.synth.active);
  check_point(state.synth.point, {at.x, v.coords[3 * nearest + 1], at.y});
  // The point differs from that sample only on the plotted axes, so the nearest sample
  // in the full space is at most `best` away.
  CHECK(state.synth.output.nearest_distance <= best + 1e-9);
  CHECK_FALSE(state.synth.output.outside_data);
  MESSAGE("real 3-D space: clicked (" << at.x << ", " << at.y << ") in (axis 1, axis 3), "
                                      << "nearest-in-projection sample " << nearest << " at "
                                      << best << "; full-space nearest distance "
                                      << state.synth.output.nearest_distance);
  // The same plot point with axis 2 at 0 (a plane through the origin), for comparison.
  Result<SynthesisResult> zero = engine.synthesize(v, {at.x, 0.0, at.y}, 4);
  REQUIRE(zero.ok());
  MESSAGE("with axis 2 = 0 instead: nearest distance "
          << zero->nearest_distance << std::string(zero->outside_data ? " (outside)" : ""));

  // Right-click: the sample nearest to the cursor on screen in this projection.
  const Vec2d target = screen_of(state, {v.coords[3 * 5], v.coords[3 * 5 + 2]});
  const Vec2d px{std::floor(target.x), std::floor(target.y)};
  const std::vector<Vec2d> projected = plot_positions(v, {0, 2});
  int expected = -1;
  double best_px = kPickRadiusPx * kPickRadiusPx;
  for (size_t i = 0; i < projected.size(); ++i) {
    const Vec2d s = screen_of(state, projected[i]);
    const double d2 = (s.x - px.x) * (s.x - px.x) + (s.y - px.y) * (s.y - px.y);
    if (d2 <= best_px) best_px = d2, expected = static_cast<int>(i);
  }
  REQUIRE(expected >= 0);
  click(state, engine, target, ImGuiMouseButton_Right);
  CHECK(state.preview.active);
  CHECK(state.preview.point == expected);

  // A typed point reaches the engine unchanged and is checked against d.
  Result<SynthesisResult> wrong = engine.synthesize(v, {0.0, 0.0}, 4);
  REQUIRE_FALSE(wrong.ok());
  CHECK(wrong.error() == "the point has 2 coordinates; the space has 3 dimensions");
}
