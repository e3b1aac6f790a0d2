#include "ui/model/shortcuts.h"

#include <algorithm>

namespace manimo::ui {

const std::vector<Shortcut>& shortcut_table() {
  using C = Command;
  static const std::vector<Shortcut> table = {
      {C::None, Key::None, false, "Left-click in the plot", "synthesise a motion there and play it",
       ""},
      {C::None, Key::None, false, "Left-drag in the plot",
       "keep synthesising as the cursor moves (playback phase kept)", ""},
      {C::None, Key::None, false, "Shift-drag in the plot",
       "a strip: motions along the line, side by side (count and export: Export tab)", ""},
      {C::None, Key::None, false, "Right-click near a sample",
       "preview that sample; hovering shows its name", ""},
      {C::None, Key::None, false, "Wheel / middle-drag in the plot",
       "zoom / pan; \"Fit\" fits the data", ""},
      {C::None, Key::None, false, "Arrows (plot hovered or focused)",
       "nudge the point (Shift: 10 px)", ""},
      {C::StepFrame, Key::LeftRight, false, "Left / Right arrows", "step one frame", ""},
      {C::TogglePlay, Key::Space, false, "Space", "play / pause", ""},
      {C::FrameCharacter, Key::F, false, "F", "frame the character", "Frame character"},
      {C::ResetView, Key::R, false, "R", "reset the view", "Reset view"},
      {C::ViewFront, Key::Num1, false, "1", "front view (a strip: side by side)", "Front view"},
      {C::ViewSide, Key::Num3, false, "3", "side view (a strip: each figure from the side)",
       "Side view"},
      {C::ViewTop, Key::Num7, false, "7", "top view", "Top view"},
      {C::PinPoint, Key::P, false, "P",
       "pin the current point (Export tab exports pinned points, or an N x M grid)", "Pin point"},
      {C::OpenSpace, Key::O, true, "Ctrl+O", "open a space file, BVH file or folder", "Open..."},
      {C::SaveSpace, Key::S, true, "Ctrl+S", "save the space file", "Save space"},
      {C::ExportBvh, Key::E, true, "Ctrl+E", "export the synthesised motion as BVH", "Export BVH"},
      {C::Screenshot, Key::F12, false, "F12", "save a PNG screenshot", "Screenshot"},
      {C::ToggleHelp, Key::F1, false, "F1", "show / hide the shortcuts", "Shortcuts"},
  };
  return table;
}

const Shortcut* shortcut_for(Command command) {
  if (command == Command::None) return nullptr;
  const std::vector<Shortcut>& t = shortcut_table();
  const auto it =
      std::find_if(t.begin(), t.end(), [&](const Shortcut& s) { return s.command == command; });
  return it == t.end() ? nullptr : &*it;
}

const char* shortcut_keys(Command command) {
  const Shortcut* s = shortcut_for(command);
  return s ? s->keys : nullptr;
}

std::vector<std::string> shortcut_help_lines() {
  std::vector<std::string> lines;
  size_t width = 0;
  for (const Shortcut& s : shortcut_table()) width = std::max(width, std::string(s.keys).size());
  for (const Shortcut& s : shortcut_table()) {
    std::string line = s.keys;
    line.resize(width + 2, ' ');
    lines.push_back(line + s.does);
  }
  return lines;
}

std::string shortcut_markdown_table() {
  std::string out = "| Input | Does |\n|---|---|\n";
  for (const Shortcut& s : shortcut_table())
    out += std::string("| ") + s.keys + " | " + s.does + " |\n";
  return out;
}

}  // namespace manimo::ui
