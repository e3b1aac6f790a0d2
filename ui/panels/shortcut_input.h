// Reading the keyboard shortcuts from ImGui's io (the table they follow is ui/model/shortcuts.h).
#pragma once
#include "ui/model/shortcuts.h"

namespace manimo::ui {

// Reads the current ImGui io against shortcut_table(). `plot_focused` (hovered or focused): arrows
// nudge the synthesis point instead of stepping frames. Plain keys are ignored while a text field
// has the keyboard.
ShortcutActions read_shortcuts(const KeyCodes& keys, bool plot_focused);

}  // namespace manimo::ui
