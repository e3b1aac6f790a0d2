// What persists between runs: window size, ImGui panel layout, recent files, a few view
// options. Stored as JSON in $XDG_CONFIG_HOME/manimo/settings.json (or
// ~/.config/manimo/settings.json), written atomically; a missing or corrupt file gives
// the defaults (and a message), never a failure to start.
#pragma once
#include <string>
#include <vector>

#include "core/base/result.h"

namespace manimo::ui {

struct Settings {
  int window_width = 1280, window_height = 720;
  std::string imgui_layout;         // ImGui's .ini text (window positions and sizes)
  std::vector<std::string> recent;  // most recent first, at most kMaxRecent
  std::string export_dir;           // "" = the current directory
  int neighbors_k = 4;
  bool show_trails = true;
  bool show_ghost = false;
};

constexpr int kMaxRecent = 10;

// The directory settings live in ("" when neither XDG_CONFIG_HOME nor HOME is set).
std::string settings_dir();
std::string settings_path();  // settings_dir() + "/settings.json"

Result<Settings> load_settings(const std::string& path);
Status save_settings(const std::string& path, const Settings& settings);
std::string settings_to_json(const Settings& settings);
Result<Settings> settings_from_json(const std::string& text, const std::string& name);

// Moves `path` to the front of the recent list (no duplicates, at most kMaxRecent).
void settings_add_recent(Settings& settings, const std::string& path);

}  // namespace manimo::ui
