#include "ui/panels/shortcut_input.h"

#include <imgui.h>

namespace manimo::ui {

namespace {
bool pressed(int key, bool repeat = false) {
  return key >= 0 && key < 512 && ImGui::IsKeyPressed(key, repeat);
}
bool named_pressed(ImGuiKey key, bool repeat) { return pressed(ImGui::GetKeyIndex(key), repeat); }
}  // namespace

ShortcutActions read_shortcuts(const KeyCodes& keys, bool plot_focused) {
  ShortcutActions a;
  const ImGuiIO& io = ImGui::GetIO();
  // Ctrl shortcuts work everywhere; plain keys not while typing in a text field.
  if (io.KeyCtrl) {
    a.save_space = pressed(keys.key_s);
    a.open_space = pressed(keys.key_o);
    a.export_bvh = pressed(keys.key_e);
  }
  a.screenshot = pressed(keys.key_f12);
  a.toggle_help = pressed(keys.key_f1);
  if (io.WantTextInput || io.KeyCtrl) return a;
  a.toggle_play = named_pressed(ImGuiKey_Space, false);
  a.frame_character = pressed(keys.key_f);
  a.pin_point = pressed(keys.key_p);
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
