#include "ui/model/shortcuts.h"

namespace manimo::ui {

const char* const* shortcut_help_lines(int* count) {
  static const char* const lines[] = {
      "Left-click in the plot      synthesise a motion there and play it",
      "Left-drag in the plot       keep synthesising as the cursor moves",
      "Right-click near a sample   preview that sample",
      "Mouse wheel / middle-drag   zoom / pan the plot",
      "Arrows (plot hovered)       nudge the point (Shift: 10 px)",
      "Left / Right arrows         step one frame",
      "Space                       play / pause",
      "F                           frame the character",
      "P                           pin the current point",
      "Ctrl+O / Ctrl+S             open / save the space file",
      "Ctrl+E                      export the synthesised motion as BVH",
      "F12                         save a PNG screenshot",
      "F1                          show / hide this help",
  };
  *count = static_cast<int>(sizeof lines / sizeof lines[0]);
  return lines;
}

}  // namespace manimo::ui
