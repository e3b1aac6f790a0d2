// The shortcut table (ui/model/shortcuts.h) and how ui/panels/shortcut_input.cpp reads it
// from ImGui's io: each key gives its action, Ctrl keys work while typing and plain keys do
// not, arrows step frames or nudge the point, and the help lines name every shortcut.
#include <doctest/doctest.h>

#include <string>
#include <vector>

#include "ui/model/shortcuts.h"
#include "ui/panels/shortcut_input.h"
#include "ui_test_harness.h"

using namespace manimo;
using namespace manimo::ui;
using manimo::test::HeadlessImGui;

namespace {
struct Modifiers {
  bool ctrl = false, shift = false, typing = false;
};

// One frame with `keys` newly down: what read_shortcuts makes of it. The keys are released
// (in a second frame) before returning, so the next call sees fresh presses.
ShortcutActions press(const std::vector<int>& keys, Modifiers mods = {},
                      bool plot_focused = false) {
  ImGuiIO& io = ImGui::GetIO();
  for (int k : keys) io.KeysDown[k] = true;
  io.KeyCtrl = mods.ctrl;
  io.KeyShift = mods.shift;
  ImGui::NewFrame();
  io.WantTextInput = mods.typing;  // NewFrame recomputes it; a focused text field sets it
  const ShortcutActions a = read_shortcuts(KeyCodes{}, plot_focused);
  ImGui::EndFrame();
  for (int k : keys) io.KeysDown[k] = false;
  io.KeyCtrl = io.KeyShift = false;
  ImGui::NewFrame();
  ImGui::EndFrame();
  return a;
}

bool any(const ShortcutActions& a) {
  return a.toggle_play || a.frame_step != 0 || a.nudge_x != 0 || a.nudge_y != 0 ||
         a.frame_character || a.toggle_help || a.save_space || a.open_space || a.export_bvh ||
         a.pin_point || a.screenshot;
}
}  // namespace

TEST_CASE("the default key codes are GLFW's: ASCII capitals and F1 = 290, F12 = 301") {
  const KeyCodes k;
  CHECK(k.key_f == 'F');
  CHECK(k.key_s == 'S');
  CHECK(k.key_o == 'O');
  CHECK(k.key_e == 'E');
  CHECK(k.key_p == 'P');
  CHECK(k.key_f1 == 290);
  CHECK(k.key_f12 == 301);
}

TEST_CASE("each plain key gives its one action") {
  HeadlessImGui imgui;
  const KeyCodes k;
  CHECK_FALSE(any(press({})));
  CHECK(press({test::kKeySpace}).toggle_play);
  CHECK(press({k.key_f}).frame_character);
  CHECK(press({k.key_p}).pin_point);
  CHECK(press({k.key_f1}).toggle_help);
  CHECK(press({k.key_f12}).screenshot);
  const ShortcutActions f = press({k.key_f});
  CHECK_FALSE(f.toggle_play);
  CHECK_FALSE(f.pin_point);
  CHECK_FALSE(f.save_space);
}

TEST_CASE("Ctrl+S, Ctrl+O and Ctrl+E save, open and export; without Ctrl the letters do not") {
  HeadlessImGui imgui;
  const KeyCodes k;
  Modifiers ctrl;
  ctrl.ctrl = true;
  CHECK(press({k.key_s}, ctrl).save_space);
  CHECK(press({k.key_o}, ctrl).open_space);
  CHECK(press({k.key_e}, ctrl).export_bvh);
  CHECK_FALSE(any(press({k.key_s})));
  CHECK_FALSE(any(press({k.key_o})));
  CHECK_FALSE(press({k.key_e}).export_bvh);
  // With Ctrl held, plain-key actions stay off (Ctrl+F is not F).
  CHECK_FALSE(press({k.key_f}, ctrl).frame_character);
}

TEST_CASE("while typing in a text field only Ctrl keys, F1 and F12 act") {
  HeadlessImGui imgui;
  const KeyCodes k;
  Modifiers typing;
  typing.typing = true;
  CHECK_FALSE(press({test::kKeySpace}, typing).toggle_play);
  CHECK_FALSE(press({k.key_p}, typing).pin_point);
  CHECK_FALSE(press({test::kKeyRight}, typing).frame_step != 0);
  CHECK(press({k.key_f1}, typing).toggle_help);
  CHECK(press({k.key_f12}, typing).screenshot);
  typing.ctrl = true;
  CHECK(press({k.key_s}, typing).save_space);
}

TEST_CASE("arrows step frames, or nudge the point by 1 px (Shift: 10 px) with the plot focused") {
  HeadlessImGui imgui;
  CHECK(press({test::kKeyRight}).frame_step == 1);
  CHECK(press({test::kKeyLeft}).frame_step == -1);
  CHECK(press({test::kKeyUp}).frame_step == 0);
  const ShortcutActions right = press({test::kKeyRight}, {}, true);
  CHECK(right.frame_step == 0);
  CHECK(right.nudge_x == 1.0);
  CHECK(right.nudge_y == 0.0);
  Modifiers shift;
  shift.shift = true;
  const ShortcutActions up_left = press({test::kKeyUp, test::kKeyLeft}, shift, true);
  CHECK(up_left.nudge_x == -10.0);
  CHECK(up_left.nudge_y == 10.0);
  CHECK(press({test::kKeyDown}, {}, true).nudge_y == -1.0);
}

TEST_CASE("the help lines name every shortcut") {
  int count = 0;
  const char* const* lines = shortcut_help_lines(&count);
  REQUIRE(count > 0);
  std::string all;
  for (int i = 0; i < count; ++i) {
    REQUIRE(lines[i] != nullptr);
    CHECK(std::string(lines[i]).size() > 3);
    all += std::string(lines[i]) + "\n";
  }
  for (const char* key : {"Space", "F ", "P ", "Ctrl+O", "Ctrl+S", "Ctrl+E", "F12", "F1 ",
                          "Left / Right arrows", "Arrows (plot hovered)"})
    CHECK_MESSAGE(all.find(key) != std::string::npos, key);
}
