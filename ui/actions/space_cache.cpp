#include "ui/actions/space_cache.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <regex>
#include <vector>

#include "ui/actions/editor_actions.h"

namespace manimo::ui {

namespace fs = std::filesystem;

std::string manimo_cache_dir() {
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg)
    return std::string(xdg) + "/manimo";
  if (const char* home = std::getenv("HOME"); home && *home)
    return std::string(home) + "/.cache/manimo";
  return "";
}

std::string built_spaces_dir() {
  const std::string cache = manimo_cache_dir();
  return cache.empty() ? "" : cache + "/built";
}

std::string built_space_path(const std::string& dir, const std::string& space_name,
                             std::time_t when) {
  if (dir.empty()) return "";
  std::tm local{};
  localtime_r(&when, &local);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", &local);
  // A space opened from a kept build is named after its file: its stamp is replaced, not
  // followed by a second one.
  std::string stem = file_stem_for(space_name);
  static const std::regex stamped("(.*)-[0-9]{8}-[0-9]{6}");
  std::smatch m;
  if (std::regex_match(stem, m, stamped)) stem = m[1].str();
  return dir + "/" + stem + "-" + stamp + ".space";
}

int prune_built_spaces(const std::string& dir, int keep) {
  std::error_code ec;
  std::vector<std::pair<fs::file_time_type, fs::path>> files;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    if (it->path().extension() != ".space") continue;
    std::error_code time_ec;
    const fs::file_time_type t = fs::last_write_time(it->path(), time_ec);
    if (!time_ec) files.emplace_back(t, it->path());
  }
  // Newest first; equal times by name, newest stamp first.
  std::sort(files.begin(), files.end(), [](const auto& a, const auto& b) {
    return a.first != b.first ? a.first > b.first : a.second > b.second;
  });
  int removed = 0;
  for (size_t i = static_cast<size_t>(std::max(keep, 0)); i < files.size(); ++i) {
    std::error_code rm_ec;
    if (fs::remove(files[i].second, rm_ec)) ++removed;
  }
  return removed;
}

}  // namespace manimo::ui
