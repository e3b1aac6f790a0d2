// Strips (shift-drag in the plot, issue 10 item 4) driven headlessly: the line made with
// synthetic mouse input and the Shift key, its evenly spaced syntheses, the side-by-side
// scene, the export of every motion, and what a plain click and errors do.
#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>

#include "fake_engine.h"
#include "test_support.h"
#include "ui/actions/editor_actions.h"
#include "ui/panels/editor.h"
#include "ui_test_harness.h"

using namespace manimo;
using namespace manimo::ui;
using namespace manimo::test;

namespace {

SpaceView square_space() {
  SpaceView v;
  v.name = "grabs";
  v.frames = 20;
  const double xy[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
  for (int i = 0; i < 4; ++i) {
    v.points.push_back({xy[i][0], xy[i][1], PointKind::SourceClip, 0});
    v.point_names.push_back("clip" + std::to_string(i));
  }
  return v;
}

// Presses at `a` with Shift held, moves to `b` over a few frames, releases: one shift-drag.
void shift_drag(EditorState& state, const Engine& engine, Vec2d a, Vec2d b) {
  ImGuiIO& io = ImGui::GetIO();
  mouse_at(a.x, a.y);
  editor_step(state, engine);
  io.KeyShift = true;
  mouse_button(ImGuiMouseButton_Left, true);
  editor_step(state, engine);
  for (int i = 1; i <= 4; ++i) {
    mouse_at(a.x + (b.x - a.x) * i / 4, a.y + (b.y - a.y) * i / 4);
    editor_step(state, engine);
  }
  mouse_button(ImGuiMouseButton_Left, false);
  editor_step(state, engine);
  io.KeyShift = false;
}

// The pixel a plot position lands on, and that pixel's plot position (ImGui floors the
// mouse to whole pixels).
Vec2d pixel_of(const EditorState& state, Vec2d plotted) {
  const Vec2d s = screen_of(state, plotted);
  return {std::floor(s.x), std::floor(s.y)};
}
Vec2d plotted_at(const EditorState& state, Vec2d pixel) {
  const LoadedSpace* s = active_space(state);
  return screen_to_space(s->plot.view, s->plot.last_rect, pixel);
}

}  // namespace

TEST_CASE_FIXTURE(FakeEditor,
                  "a shift-drag makes a strip of evenly spaced syntheses, side by side") {
  state.options.preview_on_open = false;
  editor_add_space(state, square_space(), true);
  settle(state, engine);
  state.strip.count = 5;
  const Vec2d a = pixel_of(state, {-0.8, -0.6}), b = pixel_of(state, {0.8, 0.6});
  shift_drag(state, engine, a, b);

  REQUIRE(state.strip.active);
  CHECK_FALSE(state.strip.dragging);
  REQUIRE(fake.synth_calls.size() == 5);  // the drag itself synthesised nothing
  const Vec2d from = plotted_at(state, a), to = plotted_at(state, b);
  for (int i = 0; i < 5; ++i) {
    CAPTURE(i);
    CHECK(fake.synth_calls[i].x == doctest::Approx(from.x + (to.x - from.x) * i / 4.0));
    CHECK(fake.synth_calls[i].y == doctest::Approx(from.y + (to.y - from.y) * i / 4.0));
    CHECK(fake.synth_calls[i].k == 4);
  }
  CHECK(state.log.lines.back() == "strip from=" + log_number(from.x) + "," + log_number(from.y) +
                                      " to=" + log_number(to.x) + "," + log_number(to.y) +
                                      " count=5");
  // The view: five skeletons, labelled, a body width apart along +X, nothing else.
  const SceneRequest req = editor_step(state, engine);
  REQUIRE(req.view.skeletons.size() == 5);
  // tiny_motion stands 20 cm tall (hips at 90, chest and hand at 110): 0.6 of that apart.
  const double step = 0.6 * 20;
  for (int i = 0; i < 5; ++i) {
    CHECK(req.view.skeletons[i].label == "strip " + std::to_string(i + 1));
    // The fake synthesis puts motion i's root at x = its point's x; the view adds i steps.
    const double expected_x = fake.synth_calls[i].x - fake.synth_calls[0].x + step * i;
    CHECK(req.view.skeletons[i].joint_positions[0].x() -
              req.view.skeletons[0].joint_positions[0].x() ==
          doctest::Approx(expected_x));
  }

  // Export writes every motion, named as `manimo strip` names them.
  const std::string dir = test::temp_dir("ui_strip");
  fake.written.clear();
  CHECK(editor_export_strip(state, engine, dir) == 5);
  REQUIRE(fake.written.size() == 5);
  CHECK(fake.written[0] == (std::filesystem::path(dir) / "strip_00.bvh").string());
  CHECK(fake.written[4] == (std::filesystem::path(dir) / "strip_04.bvh").string());

  // A plain click goes back to one synthesis.
  click(state, engine, pixel_of(state, {0.2, 0.1}), ImGuiMouseButton_Left);
  CHECK_FALSE(state.strip.active);
  CHECK(fake.synth_calls.size() == 6);
  const SceneRequest one = editor_step(state, engine);
  CHECK(one.view.skeletons.size() == 1);
}

TEST_CASE_FIXTURE(FakeEditor, "key 3 lays the strip out for the side view, key 1 back") {
  state.options.preview_on_open = false;
  editor_add_space(state, square_space(), true);
  settle(state, engine);
  state.strip.count = 4;
  shift_drag(state, engine, pixel_of(state, {-0.5, 0}), pixel_of(state, {0.5, 0}));
  REQUIRE(state.strip.active);
  const double step = 0.6 * 20;  // tiny_motion is 20 cm tall

  editor_run_command(state, engine, Command::ViewSide);
  CHECK(state.strip.side_view);
  CHECK(state.log.lines.back() == "view side strip");
  SceneRequest side = editor_step(state, engine);
  CHECK(side.view.camera.preset == render::ViewPreset::Side);
  REQUIRE(side.view.skeletons.size() == 4);
  for (int i = 1; i < 4; ++i) {
    CAPTURE(i);
    const Eigen::Vector3d d =
        side.view.skeletons[i].joint_positions[0] - side.view.skeletons[0].joint_positions[0];
    // Along -Z, 1.5 body steps apart; x only what the fake synthesis put there.
    CHECK(d.z() == doctest::Approx(-1.5 * step * i));
    CHECK(d.x() == doctest::Approx(fake.synth_calls[i].x - fake.synth_calls[0].x));
  }
  CHECK(editor_step(state, engine).view.camera.preset == render::ViewPreset::None);  // once

  editor_run_command(state, engine, Command::ViewFront);
  CHECK_FALSE(state.strip.side_view);
  const SceneRequest front = editor_step(state, engine);
  CHECK(front.view.camera.preset == render::ViewPreset::Front);
  const Eigen::Vector3d d =
      front.view.skeletons[1].joint_positions[0] - front.view.skeletons[0].joint_positions[0];
  CHECK(d.z() == doctest::Approx(0.0));
  CHECK(d.x() == doctest::Approx(fake.synth_calls[1].x - fake.synth_calls[0].x + step));

  editor_run_command(state, engine, Command::ViewTop);  // the layout stays
  CHECK_FALSE(state.strip.side_view);
  CHECK(editor_step(state, engine).view.camera.preset == render::ViewPreset::Top);
}

TEST_CASE_FIXTURE(FakeEditor,
                  "a shift-click alone makes no strip; a failing synthesis keeps the last") {
  editor_add_space(state, square_space(), true);
  settle(state, engine);
  const Vec2d a = pixel_of(state, {0.0, 0.0});
  shift_drag(state, engine, a, {a.x + 2, a.y + 1});  // under kMinStripPx
  CHECK_FALSE(state.strip.active);
  CHECK(fake.synth_calls.empty());

  state.strip.count = 3;
  shift_drag(state, engine, pixel_of(state, {-0.5, 0}), pixel_of(state, {0.5, 0}));
  REQUIRE(state.strip.active);
  REQUIRE(state.strip.motions.size() == 3);
  fake.fail_synthesis = true;
  shift_drag(state, engine, pixel_of(state, {0, -0.5}), pixel_of(state, {0, 0.5}));
  CHECK(state.strip.active);
  CHECK(state.strip.motions.size() == 3);  // the previous strip stays
  REQUIRE_FALSE(state.messages.errors.empty());
  CHECK(state.messages.errors.back() == "strip: synthesis failed: test");
}

TEST_CASE_FIXTURE(FakeEditor, "exporting without a strip says how to make one") {
  editor_add_space(state, square_space(), true);
  CHECK(editor_export_strip(state, engine, test::temp_dir("ui_strip_none")) == 0);
  REQUIRE_FALSE(state.messages.errors.empty());
  CHECK(state.messages.errors.back() == "no strip to export: shift-drag a line in the plot first");
  CHECK(fake.written.empty());
}
