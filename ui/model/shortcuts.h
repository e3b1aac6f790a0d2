// Keyboard shortcuts. ImGui 1.86 only knows a few named keys, so letters and F-keys are
// read through io.KeysDown[] with the platform's key codes. The defaults are GLFW's key
// codes (letters = ASCII upper case, F1 = 290, F12 = 301), which is what the GLFW backend
// puts in io.KeysDown; tests use the same codes.
#pragma once

namespace manimo::ui {

struct KeyCodes {
  int key_f = 70, key_s = 83, key_o = 79, key_e = 69, key_p = 80;
  int key_f1 = 290, key_f12 = 301;
};

// What the keyboard asked for this frame (decided from ImGui's io; applied by the editor).
struct ShortcutActions {
  bool toggle_play = false;         // Space
  int frame_step = 0;               // Left / Right arrows (no plot focus)
  double nudge_x = 0, nudge_y = 0;  // arrows with the plot focused: move the point (px)
  bool frame_character = false;     // F
  bool toggle_help = false;         // F1
  bool save_space = false;          // Ctrl+S
  bool open_space = false;          // Ctrl+O
  bool export_bvh = false;          // Ctrl+E
  bool pin_point = false;           // P
  bool screenshot = false;          // F12
};

// The help overlay's lines: "Space  play / pause", ...
const char* const* shortcut_help_lines(int* count);

}  // namespace manimo::ui
