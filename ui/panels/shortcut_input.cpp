#include "ui/panels/shortcut_input.h"

#include <imgui.h>

namespace manimo::ui {

namespace {
bool pressed(int key, bool repeat = false) {
  return key >= 0 && key < 512 && ImGui::IsKeyPressed(key, repeat);
}
bool named_pressed(ImGuiKey key, bool repeat) { return pressed(ImGui::GetKeyIndex(key), repeat); }

int key_code(const KeyCodes& keys, Key key) {
  switch (key) {
    case Key::F:
      return keys.key_f;
    case Key::R:
      return keys.key_r;
    case Key::P:
      return keys.key_p;
    case Key::O:
      return keys.key_o;
    case Key::S:
      return keys.key_s;
    case Key::E:
      return keys.key_e;
    case Key::F1:
      return keys.key_f1;
    case Key::F12:
      return keys.key_f12;
    case Key::Num1:
      return keys.key_1;
    case Key::Num3:
      return keys.key_3;
    case Key::Num7:
      return keys.key_7;
    case Key::Space:
      return ImGui::GetKeyIndex(ImGuiKey_Space);
    default:
      return -1;
  }
}
bool is_function_key(Key key) { return key == Key::F1 || key == Key::F12; }
}  // namespace

ShortcutActions read_shortcuts(const KeyCodes& keys, bool plot_focused) {
  ShortcutActions a;
  const ImGuiIO& io = ImGui::GetIO();
  // Ctrl shortcuts and F-keys work everywhere; plain keys not while typing in a text field.
  const bool typing = io.WantTextInput || io.KeyCtrl;
  for (const Shortcut& s : shortcut_table()) {
    if (s.command == Command::None || s.key == Key::LeftRight) continue;
    if (s.ctrl ? !io.KeyCtrl : (typing && !is_function_key(s.key))) continue;
    if (pressed(key_code(keys, s.key))) a.run[static_cast<int>(s.command)] = true;
  }
  if (typing) return a;
  const double step_px = io.KeyShift ? 10.0 : 1.0;
  const int left = named_pressed(ImGuiKey_LeftArrow, true),
            right = named_pressed(ImGuiKey_RightArrow, true);
  const int up = named_pressed(ImGuiKey_UpArrow, true),
            down = named_pressed(ImGuiKey_DownArrow, true);
  if (plot_focused) {
    a.nudge_x = (right - left) * step_px;
    a.nudge_y = (up - down) * step_px;
  } else {
    a.frame_step = right - left;
  }
  return a;
}

}  // namespace manimo::ui
