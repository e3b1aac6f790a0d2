// The editor's physical control on the real engine: the colour list offers the physical
// quantities (constant ones flagged), the space's semantic directions are labelled, and a
// wrist target solves to a point that the synthesis then shows, with its --log line.
#include <doctest/doctest.h>

#include <algorithm>
#include <regex>

#include "test_support.h"
#include "ui/actions/editor_actions.h"
#include "ui/actions/target_actions.h"
#include "ui/engine/engine_core.h"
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
