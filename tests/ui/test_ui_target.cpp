// The editor's physical control on the real engine: the colour list offers the physical
// quantities (constant ones flagged), the space's semantic directions are labelled, and a
// wrist target solves to a point that the synthesis then shows, with its --log line.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <regex>

#include "test_support.h"
#include "ui/actions/editor_actions.h"
#include "ui/actions/target_actions.h"
#include "ui/engine/engine_core.h"
#include "ui/model/target_gizmo.h"
#include "ui_test_harness.h"

using namespace manimo;
using namespace manimo::ui;

namespace {
const std::string kSpaces = std::string(MANIMO_SOURCE_DIR) + "/assets/demo/spaces/";

const QuantityColumn* column(const SpaceView& v, const std::string& name) {
  for (const QuantityColumn& c : v.quantities)
    if (c.name == name) return &c;
  return nullptr;
}
}  // namespace

TEST_CASE("the colour list is exactly the physical quantities, constant ones flagged") {
  Engine engine = make_core_engine();
  auto steps = engine.open_space(kSpaces + "step_over.space");
  REQUIRE_MESSAGE(steps, steps.error());
  std::vector<std::string> names;
  for (const QuantityColumn& c : steps->quantities) names.push_back(c.name);
  CHECK(names == std::vector<std::string>{"wrist_peak.x", "wrist_peak.y", "wrist_peak.z",
                                          "wrist_end.x", "wrist_end.y", "wrist_end.z",
                                          "foot_clearance_left", "foot_clearance_right",
                                          "root_speed", "cadence", "turn_rate"});
  REQUIRE(column(*steps, "wrist_end.y"));
  CHECK(column(*steps, "wrist_end.y")->constant);  // the step-overs' hand stays put
  CHECK_FALSE(column(*steps, "foot_clearance_left")->constant);
  CHECK(column(*steps, "foot_clearance_left")->arrows.size() == 81);
  // The two principal directions: the feet (the paper's L and R).
  REQUIRE(steps->directions.size() == 2);
  std::vector<std::string> labels = {steps->directions[0].quantity, steps->directions[1].quantity};
  std::sort(labels.begin(), labels.end());
  CHECK(labels == std::vector<std::string>{"foot_clearance_left", "foot_clearance_right"});
}

TEST_CASE("a wrist target solves to a point: synthesis there, a log line, the residual") {
  test::HeadlessImGui imgui;
  Engine engine = make_core_engine();
  EditorState state;
  REQUIRE(editor_open_space(state, engine, kSpaces + "grab.space"));
  state.target.enabled = true;
  state.target.quantity = 1;
  state.target.value = {-50, 150, 40};  // grab_high_right's own target
  REQUIRE(editor_solve_target(state, engine));
  CHECK(state.target.solved);
  CHECK(state.target.error_cm < 0.01);
  CHECK_FALSE(state.target.outside);
  CHECK(state.synth.active);
  CHECK(state.synth.point == state.target.point);
  const std::regex line(
      R"(solve target=wrist_end=-50,150,40 point=[-+0-9.e]+,[-+0-9.e]+ error=[-+0-9.e]+)");
  REQUIRE(!state.log.lines.empty());
  CHECK(std::regex_match(state.log.lines.back(), line));
  CHECK(state.messages.status.find("error 0.00 cm") != std::string::npos);
  // Drawn in a frame, the Target row logs where its fields are (for real-mouse scripts)
  // once, and does not solve again while nothing changes.
  test::editor_step(state, engine);
  test::editor_step(state, engine);
  CHECK(state.target.solves == 1);
  CHECK(std::count_if(state.log.lines.begin(), state.log.lines.end(), [](const std::string& l) {
          return l.rfind("layout target_x=", 0) == 0;
        }) == 1);

  // Moving the target moves the point; with exact the wrist meets it.
  const std::vector<double> before = state.target.point;
  state.target.value = {-25, 125, 40};
  state.target.exact = true;
  REQUIRE(editor_solve_target(state, engine));
  CHECK(state.target.point != before);
  CHECK(state.target.error_cm < 0.5);
  CHECK(state.target.error_before_cm >= state.target.error_cm);
  CHECK(state.messages.status.find("before the arm correction") != std::string::npos);

  // Beyond the space's reach: reported, and still a valid point.
  state.target.exact = false;
  state.target.value = {60, 200, 40};
  REQUIRE(editor_solve_target(state, engine));
  CHECK(state.target.outside);
  CHECK(state.messages.status.find("outside what the space reaches") != std::string::npos);
  CHECK(state.target.solves == 3);
}

TEST_CASE("solving without a space or without the hook is one error, the state unchanged") {
  EditorState state;
  Engine engine;
  CHECK_FALSE(editor_solve_target(state, engine));
  CHECK(state.messages.errors.back() ==
        "no space is loaded: open a space file or build one from BVH clips");
  CHECK_FALSE(state.target.solved);
}

TEST_CASE("the target gizmo: a press on its marker in the 3D view drags the target and re-solves") {
  test::HeadlessImGui imgui;
  Engine engine = make_core_engine();
  EditorState state;
  state.options.preview_on_open = false;
  REQUIRE(editor_open_space(state, engine, kSpaces + "grab.space"));
  state.target.enabled = true;
  state.target.quantity = 1;
  state.target.value = {-25, 125, 40};
  REQUIRE(editor_solve_target(state, engine));
  state.playback.playing = false;
  // An image drawn with an orthographic camera looking along -Z: 1 px = 0.5 cm across and up.
  render::ViewportImage image;
  image.texture_id = 1;
  image.width_px = 400, image.height_px = 400;
  image.has_camera = true;
  const float m[16] = {1 / 100.0f,   0, 0, 0,     0, 1 / 100.0f, 0, 0, 0, 0,
                       -1 / 1000.0f, 0, 0, -1.0f, 0, 1};  // x / 100, (y - 100) / 100, -z / 1000
  std::copy(m, m + 16, image.view_projection);
  auto frame = [&] {
    ImGui::NewFrame();
    SceneRequest r = editor_frame(state, engine, image, 1.0 / 60.0);
    ImGui::Render();
    return r;
  };
  test::mouse_at(-1, -1);
  frame();
  const SceneRequest before = frame();
  // The marker is drawn (a cross of three lines and a ring) at the solved target.
  int marker_lines = 0;
  for (const render::Trail& tr : before.view.trails)
    if (tr.points.size() == 2 &&
        (tr.points[0] + tr.points[1])
            .isApprox(2 * Eigen::Vector3d(state.target.world[0], state.target.world[1],
                                          state.target.world[2])))
      ++marker_lines;
  CHECK(marker_lines == 3);
  // Paused, the marker's window position is logged.
  const auto logged =
      std::find_if(state.log.lines.rbegin(), state.log.lines.rend(),
                   [](const std::string& l) { return l.rfind("gizmo x=", 0) == 0; });
  REQUIRE(logged != state.log.lines.rend());
  const double gx = state.target.gizmo_screen[0], gy = state.target.gizmo_screen[1];
  CHECK(*logged == "gizmo x=" + std::to_string(static_cast<int>(std::lround(gx))) +
                       " y=" + std::to_string(static_cast<int>(std::lround(gy))));

  // Press on it, move 20 px right and 10 px up, release: the target moves 10 cm along the
  // world's x and 5 cm up (in the body frame: along its axes), and the point follows.
  const std::array<double, 3> value = state.target.value;
  const std::vector<double> point = state.target.point;
  const int solves = state.target.solves;
  const auto log_before = static_cast<std::ptrdiff_t>(state.log.lines.size());
  test::mouse_at(std::floor(gx), std::floor(gy));
  frame();
  test::mouse_button(ImGuiMouseButton_Left, true);
  frame();
  CHECK(state.target.gizmo_dragging);
  for (int i = 1; i <= 4; ++i) {
    test::mouse_at(std::floor(gx) + 5 * i, std::floor(gy) - 2.5 * i);
    frame();
  }
  test::mouse_button(ImGuiMouseButton_Left, false);
  frame();
  CHECK_FALSE(state.target.gizmo_dragging);
  CHECK(state.target.solves > solves);
  const std::array<double, 3> body =
      body_move_of({10, 5, 0}, state.target.body_x_world, state.target.body_z_world);
  for (int a = 0; a < 3; ++a)
    CHECK(state.target.value[a] - value[a] == doctest::Approx(body[a]).epsilon(0.02));
  CHECK(state.target.point != point);
  // Each solve of the drag logged its line (the marker's new position may follow it).
  CHECK(std::count_if(state.log.lines.begin() + log_before, state.log.lines.end(),
                      [](const std::string& l) {
                        return l.rfind("solve target=wrist_end=", 0) == 0;
                      }) == state.target.solves - solves);
  // The view did not turn while the gizmo was dragged.
  CHECK(before.view.camera.orbit_dx_px == 0);

  // A press away from the marker turns the view as before, the target stays.
  const std::array<double, 3> kept = state.target.value;
  test::mouse_at(std::floor(gx) + 100, std::floor(gy) + 100);
  frame();
  test::mouse_button(ImGuiMouseButton_Left, true);
  frame();
  test::mouse_at(std::floor(gx) + 130, std::floor(gy) + 100);
  const SceneRequest turned = frame();
  test::mouse_button(ImGuiMouseButton_Left, false);
  frame();
  CHECK(state.target.value == kept);
  CHECK(turned.view.camera.orbit_dx_px != 0);
}
