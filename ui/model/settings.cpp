#include "ui/model/settings.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "core/base/atomic_file.h"
#include "ui/model/json_bytes.h"

namespace manimo::ui {

std::string settings_dir() {
  if (const char* xdg = std::getenv("XDG_CONFIG_HOME"); xdg && *xdg)
    return std::string(xdg) + "/manimo";
  if (const char* home = std::getenv("HOME"); home && *home)
    return std::string(home) + "/.config/manimo";
  return "";
}

std::string settings_path() {
  const std::string dir = settings_dir();
  return dir.empty() ? "" : dir + "/settings.json";
}

std::string settings_to_json(const Settings& s) {
  nlohmann::json j;
  j["version"] = 1;
  j["window"] = {{"width", s.window_width}, {"height", s.window_height}};
  // Paths (and ImGui's layout text, which holds window titles) may not be UTF-8.
  j["imgui_layout"] = bytes_to_json(s.imgui_layout);
  nlohmann::json recent = nlohmann::json::array();
  for (const std::string& r : s.recent) recent.push_back(bytes_to_json(r));
  j["recent"] = recent;
  j["export_dir"] = bytes_to_json(s.export_dir);
  j["neighbors_k"] = s.neighbors_k;
  j["show_trails"] = s.show_trails;
  j["show_ghost"] = s.show_ghost;
  return j.dump(2) + "\n";
}

Result<Settings> settings_from_json(const std::string& text, const std::string& name) {
  nlohmann::json j = nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded() || !j.is_object())
    return Error{name + ": not a JSON object; using default settings"};
  Settings s;
  try {
    if (j.contains("window")) {
      s.window_width = std::clamp(j["window"].value("width", s.window_width), 320, 16384);
      s.window_height = std::clamp(j["window"].value("height", s.window_height), 240, 16384);
    }
    if (j.contains("imgui_layout")) bytes_from_json(j["imgui_layout"], s.imgui_layout);
    if (j.contains("recent") && j["recent"].is_array())
      for (const auto& r : j["recent"]) {
        std::string path;
        if (bytes_from_json(r, path) && s.recent.size() < static_cast<size_t>(kMaxRecent))
          s.recent.push_back(path);
      }
    if (j.contains("export_dir")) bytes_from_json(j["export_dir"], s.export_dir);
    s.neighbors_k = std::clamp(j.value("neighbors_k", s.neighbors_k), 1, 64);
    s.show_trails = j.value("show_trails", s.show_trails);
    s.show_ghost = j.value("show_ghost", s.show_ghost);
  } catch (const nlohmann::json::exception& e) {
    return Error{name + ": " + e.what() + "; using default settings"};
  }
  return s;
}

Result<Settings> load_settings(const std::string& path) {
  Result<std::string> text = read_file(path);
  if (!text) return Error{text.error()};
  return settings_from_json(*text, path);
}

Status save_settings(const std::string& path, const Settings& settings) {
  std::error_code ec;
  std::filesystem::create_directories(std::filesystem::path(path).parent_path(), ec);
  if (ec) return Error{path + ": cannot create its directory: " + ec.message()};
  return write_file_atomically(path, settings_to_json(settings));
}

void settings_add_recent(Settings& settings, const std::string& path) {
  auto& r = settings.recent;
  r.erase(std::remove(r.begin(), r.end(), path), r.end());
  r.insert(r.begin(), path);
  if (r.size() > static_cast<size_t>(kMaxRecent)) r.resize(kMaxRecent);
}

}  // namespace manimo::ui
