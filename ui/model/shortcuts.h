// The editor's keyboard and mouse shortcuts: one table that the key handler
// (ui/panels/shortcut_input.cpp), the menu labels, the F1 help and the README's shortcut
// section all come from (tests/ui/test_shortcuts.cpp checks the README against it).
// ImGui 1.86 only knows a few named keys, so letters and F-keys are read through
// io.KeysDown[] with the platform's key codes. The defaults are GLFW's key codes
// (letters = ASCII upper case, F1 = 290, F12 = 301), which is what the GLFW backend puts in
// io.KeysDown; tests use the same codes.
#pragma once
#include <string>
#include <vector>

namespace manimo::ui {

struct KeyCodes {
  int key_f = 70, key_s = 83, key_o = 79, key_e = 69, key_p = 80, key_r = 82;
  int key_f1 = 290, key_f12 = 301;
  int key_1 = 49, key_3 = 51, key_7 = 55;  // the digits above the letters
};

// What a shortcut does; the editor runs one through editor_run_command, whether it came
// from the keyboard or the menu.
enum class Command {
  None,  // a mouse gesture or a key handled by the plot: listed for the help only
  TogglePlay,
  StepFrame,
  FrameCharacter,
  ResetView,
  ViewFront,
  ViewSide,
  ViewTop,
  PinPoint,
  OpenSpace,
  SaveSpace,
  ExportBvh,
  Screenshot,
  ToggleHelp,
};
constexpr int kCommandCount = static_cast<int>(Command::ToggleHelp) + 1;

// Which key fires a command: a letter or F-key from KeyCodes, or a named ImGui key.
enum class Key { None, Space, LeftRight, F, R, P, O, S, E, F1, F12, Num1, Num3, Num7 };

struct Shortcut {
  Command command;
  Key key;
  bool ctrl;
  const char* keys;  // as the help, the menu and the README show it ("Ctrl+S")
  const char* does;  // what it does, in the words of the help
  const char* menu;  // the menu item that runs it ("" when it has none)
};

// The table, in the help's order.
const std::vector<Shortcut>& shortcut_table();
// The row of a command (its first row); nullptr for Command::None or a command not in it.
const Shortcut* shortcut_for(Command command);
// The key text of a command for a menu item ("Ctrl+S"), nullptr when it has none.
const char* shortcut_keys(Command command);

// The help overlay's lines: "Space                       play / pause", ...
std::vector<std::string> shortcut_help_lines();
// The README's table: "| Input | Does |", "|---|---|", "| Space | play / pause |", ...
std::string shortcut_markdown_table();

// What the keyboard asked for this frame (decided from ImGui's io; applied by the editor).
struct ShortcutActions {
  bool run[kCommandCount] = {};     // commands whose key was pressed (not StepFrame)
  int frame_step = 0;               // Left / Right arrows (plot neither hovered nor focused)
  double nudge_x = 0, nudge_y = 0;  // arrows with the plot hovered or focused: move the point (px)
  bool fired(Command c) const { return run[static_cast<int>(c)]; }
};

}  // namespace manimo::ui
