// The shortcut table (ui/model/shortcuts.h: the one source of the key handler, the menu, the
// F1 help and the README's shortcut section) and how ui/panels/shortcut_input.cpp reads it
// from ImGui's io: each key gives its action, Ctrl keys work while typing and plain keys do
// not, arrows step frames or nudge the point, and the help lines name every shortcut.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "test_support.h"
#include "ui/model/shortcuts.h"
#include "ui/panels/shortcut_input.h"
#include "ui_test_harness.h"

using namespace manimo;
using namespace manimo::ui;
using namespace manimo::test;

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
  for (bool r : a.run)
    if (r) return true;
  return a.frame_step != 0 || a.nudge_x != 0 || a.nudge_y != 0;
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
  CHECK(press({test::kKeySpace}).fired(Command::TogglePlay));
  CHECK(press({k.key_f}).fired(Command::FrameCharacter));
  CHECK(press({k.key_p}).fired(Command::PinPoint));
  CHECK(press({k.key_f1}).fired(Command::ToggleHelp));
  CHECK(press({k.key_f12}).fired(Command::Screenshot));
  CHECK(press({k.key_1}).fired(Command::ViewFront));
  CHECK(press({k.key_3}).fired(Command::ViewSide));
  CHECK(press({k.key_7}).fired(Command::ViewTop));
  CHECK(k.key_1 == '1');
  CHECK(k.key_3 == '3');
  const ShortcutActions f = press({k.key_f});
  CHECK_FALSE(f.fired(Command::TogglePlay));
  CHECK_FALSE(f.fired(Command::PinPoint));
  CHECK_FALSE(f.fired(Command::SaveSpace));
}

TEST_CASE("Ctrl+S, Ctrl+O and Ctrl+E save, open and export; without Ctrl the letters do not") {
  HeadlessImGui imgui;
  const KeyCodes k;
  Modifiers ctrl;
  ctrl.ctrl = true;
  CHECK(press({k.key_s}, ctrl).fired(Command::SaveSpace));
  CHECK(press({k.key_o}, ctrl).fired(Command::OpenSpace));
  CHECK(press({k.key_e}, ctrl).fired(Command::ExportBvh));
  CHECK_FALSE(any(press({k.key_s})));
  CHECK_FALSE(any(press({k.key_o})));
  CHECK_FALSE(press({k.key_e}).fired(Command::ExportBvh));
  // With Ctrl held, plain-key actions stay off (Ctrl+F is not F).
  CHECK_FALSE(press({k.key_f}, ctrl).fired(Command::FrameCharacter));
}

TEST_CASE("while typing in a text field only Ctrl keys, F1 and F12 act") {
  HeadlessImGui imgui;
  const KeyCodes k;
  Modifiers typing;
  typing.typing = true;
  CHECK_FALSE(press({test::kKeySpace}, typing).fired(Command::TogglePlay));
  CHECK_FALSE(press({k.key_p}, typing).fired(Command::PinPoint));
  CHECK_FALSE(press({k.key_3}, typing).fired(Command::ViewSide));  // a digit typed in a field
  CHECK_FALSE(press({test::kKeyRight}, typing).frame_step != 0);
  CHECK(press({k.key_f1}, typing).fired(Command::ToggleHelp));
  CHECK(press({k.key_f12}, typing).fired(Command::Screenshot));
  typing.ctrl = true;
  CHECK(press({k.key_s}, typing).fired(Command::SaveSpace));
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
  const std::vector<std::string> lines = shortcut_help_lines();
  REQUIRE(!lines.empty());
  std::string all;
  for (const std::string& line : lines) {
    CHECK(line.size() > 3);
    all += line + "\n";
  }
  for (const char* key : {"Space", "F ", "P ", "Ctrl+O", "Ctrl+S", "Ctrl+E", "F12", "F1 ",
                          "Left / Right arrows", "Arrows (plot hovered"})
    CHECK_MESSAGE(all.find(key) != std::string::npos, key);
}

namespace {
std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

struct RecordingEngine {
  std::vector<std::string> saved, written;
  Engine hooks() {
    Engine e;
    e.save_space = [this](const SpaceView&, const std::string& path) -> Status {
      saved.push_back(path);
      return ok_status();
    };
    e.write_bvh = [this](const std::string& path, const Motion&) -> Status {
      written.push_back(path);
      return ok_status();
    };
    return e;
  }
};

SpaceView two_points() {
  SpaceView v;
  v.name = "walks";
  v.frames = 10;
  v.points = {{0, 0, PointKind::SourceClip, -1}, {1, 0, PointKind::SourceClip, -1}};
  v.point_names = {"a", "b"};
  return v;
}
}  // namespace

TEST_CASE("the README's shortcut section is the table's") {
  const std::string readme = read_text(std::string(MANIMO_SOURCE_DIR) + "/README.md");
  const std::string begin = "<!-- shortcuts: generated from ui/model/shortcuts.h";
  const size_t a = readme.find(begin);
  REQUIRE(a != std::string::npos);
  const size_t table = readme.find('\n', a) + 1;
  const size_t b = readme.find("<!-- shortcuts end -->", table);
  REQUIRE(b != std::string::npos);
  CHECK(readme.substr(table, b - table) == shortcut_markdown_table());
}

TEST_CASE("every command has one row and one key; the help lists every row") {
  std::set<Command> commands;
  std::set<std::pair<int, bool>> keys;
  for (const Shortcut& s : shortcut_table()) {
    if (s.command == Command::None) continue;
    CHECK_MESSAGE(commands.insert(s.command).second, s.keys);
    CHECK_MESSAGE(keys.insert({static_cast<int>(s.key), s.ctrl}).second, s.keys);
  }
  CHECK(commands.size() == kCommandCount - 1);  // all but None
  const std::vector<std::string> help = shortcut_help_lines();
  REQUIRE(help.size() == shortcut_table().size());
  for (size_t i = 0; i < help.size(); ++i) {
    CHECK(help[i].rfind(shortcut_table()[i].keys, 0) == 0);
    CHECK(help[i].find(shortcut_table()[i].does) != std::string::npos);
  }
  CHECK(std::string(shortcut_keys(Command::SaveSpace)) == "Ctrl+S");
  CHECK(std::string(shortcut_for(Command::SaveSpace)->menu) == "Save space");
}

TEST_CASE("Ctrl+S and the menu's Save space save the same file, logged as save") {
  HeadlessImGui imgui;
  RecordingEngine fake;
  const Engine engine = fake.hooks();
  EditorState state;
  SpaceView v = two_points();
  v.file = "opened.manimo";
  editor_add_space(state, v, true);
  settle(state, engine);
  editor_step(state, engine, {state.keys.key_s}, /*ctrl=*/true);
  REQUIRE(fake.saved.size() == 1);
  CHECK(fake.saved[0] == "opened.manimo");
  CHECK(state.log.lines.back() == "save path=opened.manimo");
  editor_run_command(state, engine, Command::SaveSpace);  // what the menu item runs
  REQUIRE(fake.saved.size() == 2);
  CHECK(fake.saved[1] == fake.saved[0]);
}

TEST_CASE("Ctrl+E asks before overwriting an existing file") {
  HeadlessImGui imgui;
  RecordingEngine fake;
  const Engine engine = fake.hooks();
  EditorState state;
  editor_add_space(state, two_points(), true);
  settle(state, engine);
  state.synth.active = true;
  state.synth.output.motion = tiny_motion(10);
  const std::filesystem::path dir = temp_dir("overwrite");
  state.exporting.path = (dir / "walk.bvh").string();
  editor_step(state, engine, {state.keys.key_e}, true);  // a new file: written at once
  REQUIRE(fake.written.size() == 1);
  editor_step(state, engine);  // Ctrl+E released, so the next one is a fresh press
  { std::ofstream(state.exporting.path) << "existing"; }
  editor_step(state, engine, {state.keys.key_e}, true);
  CHECK(fake.written.size() == 1);  // not yet: the editor asks
  CHECK(state.exporting.overwrite_pending == state.exporting.path);
  editor_step(state, engine);  // the question is shown
  CHECK(ImGui::IsPopupOpen("Overwrite file?", ImGuiPopupFlags_AnyPopupId));
  editor_confirm_overwrite(state, engine, false);
  CHECK(fake.written.size() == 1);
  CHECK(state.exporting.overwrite_pending.empty());
  editor_step(state, engine, {state.keys.key_e}, true);
  editor_confirm_overwrite(state, engine, true);
  REQUIRE(fake.written.size() == 2);
  CHECK(state.log.lines.back() == "export path=" + state.exporting.path);
}
