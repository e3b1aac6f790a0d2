// Settings persistence and the action-log line formats.
#include <doctest/doctest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>

#include "core/base/atomic_file.h"
#include "test_support.h"
#include "ui/model/action_log.h"
#include "ui/model/settings.h"

using namespace manimo;
using namespace manimo::ui;

TEST_CASE("settings round-trip through an atomic JSON file") {
  Settings s;
  s.window_width = 1600, s.window_height = 900;
  s.imgui_layout = "[Window][Semantic space]\nPos=0,19\nSize=576,421\n";
  s.recent = {"/data/walks.space", "/data/grabs"};
  s.neighbors_k = 6;
  s.show_ghost = true;
  const std::string dir = test::temp_dir("ui_settings");
  const std::string path = dir + "/nested/settings.json";
  REQUIRE(save_settings(path, s).ok());
  Result<Settings> back = load_settings(path);
  REQUIRE(back.ok());
  CHECK(back->window_width == 1600);
  CHECK(back->window_height == 900);
  CHECK(back->imgui_layout == s.imgui_layout);
  CHECK(back->recent == s.recent);
  CHECK(back->neighbors_k == 6);
  CHECK(back->show_ghost);
  // No temporary files are left beside it.
  int files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir + "/nested"))
    files += e.is_regular_file();
  CHECK(files == 1);
}

TEST_CASE("bad settings give a message naming the file; out-of-range values are clamped") {
  Result<Settings> bad = settings_from_json("{not json", "/x/settings.json");
  REQUIRE_FALSE(bad.ok());
  CHECK(bad.error() == "/x/settings.json: not a JSON object; using default settings");
  Result<Settings> wrong_type = settings_from_json(R"({"window": {"width": "wide"}})", "s.json");
  REQUIRE_FALSE(wrong_type.ok());
  CHECK(wrong_type.error().rfind("s.json: ", 0) == 0);
  Result<Settings> clamped = settings_from_json(
      R"({"window": {"width": 5, "height": 99999}, "neighbors_k": 0})", "s.json");
  REQUIRE(clamped.ok());
  CHECK(clamped->window_width == 320);
  CHECK(clamped->window_height == 16384);
  CHECK(clamped->neighbors_k == 1);
  Result<Settings> missing = load_settings("/nonexistent/settings.json");
  CHECK_FALSE(missing.ok());
}

TEST_CASE("recent files: most recent first, no duplicates, at most kMaxRecent") {
  Settings s;
  for (int i = 0; i < 15; ++i) settings_add_recent(s, "f" + std::to_string(i));
  CHECK(s.recent.size() == static_cast<size_t>(kMaxRecent));
  CHECK(s.recent.front() == "f14");
  settings_add_recent(s, "f10");
  CHECK(s.recent.front() == "f10");
  CHECK(s.recent.size() == static_cast<size_t>(kMaxRecent));
  CHECK(std::count(s.recent.begin(), s.recent.end(), "f10") == 1);
}

TEST_CASE("settings live under XDG_CONFIG_HOME, else ~/.config") {
  const char* old_xdg = std::getenv("XDG_CONFIG_HOME");
  const std::string keep = old_xdg ? old_xdg : "";
  setenv("XDG_CONFIG_HOME", "/tmp/cfg", 1);
  CHECK(settings_path() == "/tmp/cfg/manimo/settings.json");
  unsetenv("XDG_CONFIG_HOME");
  const char* home = std::getenv("HOME");
  if (home && *home) CHECK(settings_path() == std::string(home) + "/.config/manimo/settings.json");
  if (!keep.empty()) setenv("XDG_CONFIG_HOME", keep.c_str(), 1);
}

TEST_CASE("the --log lines") {
  ActionLog log;
  log_open(log, "/data/walks");
  log_build(log, 2000, 3.25);
  log_synthesize(log, 0.125, -1.5, 4);
  log_preview(log, "walk_normal_1");
  log_export(log, "out.bvh");
  log_error(log, "x.bvh:3: unknown keyword 'HIERARCH'");
  REQUIRE(log.lines.size() == 6);
  CHECK(log.lines[0] == "open path=/data/walks");
  CHECK(log.lines[1] == "build samples=2000 seconds=3.25");
  CHECK(log.lines[2] == "synthesize x=0.125 y=-1.5 k=4");
  CHECK(log.lines[3] == "preview sample=walk_normal_1");
  CHECK(log.lines[4] == "export path=out.bvh");
  CHECK(log.lines[5] == "error message=x.bvh:3: unknown keyword 'HIERARCH'");
  CHECK(log_number(1.0 / 3) == "0.333333");
  CHECK(log_number(-2e-7) == "-2e-07");
}

TEST_CASE("settings keep paths that are not UTF-8 (Latin-1 archives) byte for byte") {
  Settings s;
  settings_add_recent(s, "/data/caf\xE9.space");
  settings_add_recent(s, "/data/walks.space");
  s.export_dir = "/out/\x82\xA0";
  s.imgui_layout = "[Window][caf\xE9]\nPos=1,2\n";
  const std::string path = manimo::test::temp_dir("settings-latin1") + "/settings.json";
  REQUIRE(save_settings(path, s).ok());
  auto back = load_settings(path);
  REQUIRE_MESSAGE(back.ok(), back.error());
  CHECK(back->recent == std::vector<std::string>{"/data/walks.space", "/data/caf\xE9.space"});
  CHECK(back->export_dir == "/out/\x82\xA0");
  CHECK(back->imgui_layout == s.imgui_layout);
}
