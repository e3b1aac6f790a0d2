#include "ui/model/file_browser.h"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <system_error>

namespace manimo::ui {

namespace fs = std::filesystem;

namespace {

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// Lexically normal and without a trailing slash ("/" stays "/").
std::string normal(const fs::path& p) {
  std::string s = p.lexically_normal().string();
  while (s.size() > 1 && s.back() == '/') s.pop_back();
  return s.empty() ? "/" : s;
}

bool is_folder(const std::string& path) {
  std::error_code ec;
  return fs::is_directory(path, ec);
}

void pick(FileBrowser& b, const std::string& path) {
  b.chosen = path;
  b.error.clear();
  b.visible = false;
}

}  // namespace

bool file_browser_keeps(const std::vector<std::string>& extensions, const std::string& file_name) {
  if (extensions.empty()) return true;
  const std::string name = lower(file_name);
  for (const std::string& e : extensions)
    if (name.size() > e.size() && name.compare(name.size() - e.size(), e.size(), lower(e)) == 0)
      return true;
  return false;
}

std::string typed_path(const std::string& typed) {
  std::string s = typed;
  auto blank = [](char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; };
  while (!s.empty() && blank(s.back())) s.pop_back();
  s.erase(s.begin(), std::find_if_not(s.begin(), s.end(), blank));
  if (s.size() >= 2 && (s.front() == '\'' || s.front() == '"') && s.back() == s.front())
    s = s.substr(1, s.size() - 2);
  if (s.rfind("file://", 0) == 0) s = s.substr(7);  // a file manager's copied location
  if (s == "~" || s.rfind("~/", 0) == 0) {
    const char* home = std::getenv("HOME");
    if (home && *home) s = std::string(home) + s.substr(1);
  }
  return s;
}

std::string file_browser_resolve(const std::string& typed, const std::string& base) {
  const std::string s = typed_path(typed);
  if (s.empty()) return normal(base);
  const fs::path p(s);
  return normal(p.is_absolute() ? p : fs::path(base) / p);
}

bool file_browser_list(FileBrowser& b, const std::string& folder) {
  b.entries.clear();
  b.selected = -1;
  b.hidden_files = 0;
  b.error.clear();
  b.folder = normal(fs::path(folder));
  std::error_code ec;
  if (!fs::exists(b.folder, ec)) {
    b.error = "cannot open " + b.folder + ": no such folder";
    return false;
  }
  if (!fs::is_directory(b.folder, ec)) {
    b.error = "cannot open " + b.folder + ": not a folder";
    return false;
  }
  fs::directory_iterator it(b.folder, ec);
  if (ec) {
    b.error = "cannot open " + b.folder + ": " + ec.message();
    return false;
  }
  std::vector<FileEntry> folders, files;
  for (; it != fs::directory_iterator(); it.increment(ec)) {
    if (ec) {
      b.error = "cannot read all of " + b.folder + ": " + ec.message();
      break;
    }
    const std::string name = it->path().filename().string();
    if (name.empty() || name[0] == '.') continue;
    std::error_code type_ec;
    if (it->is_directory(type_ec)) {
      folders.push_back({name, true, 0});
    } else if (file_browser_keeps(b.extensions, name)) {
      std::error_code size_ec;
      const std::uintmax_t size = it->file_size(size_ec);
      files.push_back({name, false, size_ec ? 0 : size});
    } else {
      ++b.hidden_files;
    }
  }
  auto by_name = [](const FileEntry& a, const FileEntry& c) { return a.name < c.name; };
  std::sort(folders.begin(), folders.end(), by_name);
  std::sort(files.begin(), files.end(), by_name);
  b.entries = std::move(folders);
  b.entries.insert(b.entries.end(), files.begin(), files.end());
  return b.error.empty();
}

void file_browser_show(FileBrowser& b, FileDialogMode mode, const std::string& title,
                       const std::string& folder, const std::vector<std::string>& extensions,
                       bool pick_folders, const std::string& name) {
  b.visible = true;
  b.mode = mode;
  b.title = title;
  b.extensions = extensions;
  b.pick_folders = pick_folders;
  b.name = name;
  b.chosen.clear();
  b.focus_name = true;
  std::error_code ec;
  const std::string cwd = fs::current_path(ec).string();
  const std::string start = file_browser_resolve(folder, cwd.empty() ? "/" : cwd);
  if (!file_browser_list(b, start) && is_folder(cwd) && start != normal(cwd)) {
    const std::string why = b.error;  // say why the asked-for folder is not shown
    file_browser_list(b, cwd);
    b.error = why;
  }
}

void file_browser_up(FileBrowser& b) {
  const fs::path parent = fs::path(b.folder).parent_path();
  file_browser_list(b, parent.empty() ? "/" : parent.string());
}

void file_browser_select(FileBrowser& b, int index) {
  if (index < 0 || index >= static_cast<int>(b.entries.size())) {
    b.selected = -1;
    return;
  }
  b.selected = index;
  if (!b.entries[index].is_folder) b.name = b.entries[index].name;
}

void file_browser_activate(FileBrowser& b, int index) {
  if (index < 0 || index >= static_cast<int>(b.entries.size())) return;
  const FileEntry e = b.entries[index];
  const std::string path = normal(fs::path(b.folder) / e.name);
  if (e.is_folder) {
    file_browser_list(b, path);
    return;
  }
  b.name = e.name;
  pick(b, path);
}

bool file_browser_accept(FileBrowser& b) {
  const bool typed = b.name.find_first_not_of(" \t") != std::string::npos;
  if (!typed) {
    if (b.selected >= 0 && b.selected < static_cast<int>(b.entries.size())) {
      file_browser_activate(b, b.selected);
      return !b.visible;
    }
    if (b.mode == FileDialogMode::Open && b.pick_folders) return file_browser_pick_folder(b);
    b.error = b.mode == FileDialogMode::Save ? "type a file name to save as" : "choose a file";
    return false;
  }
  const std::string path = file_browser_resolve(b.name, b.folder);
  if (is_folder(path)) {
    // Typing a folder's path shows it (the name field is cleared for a file name).
    if (file_browser_list(b, path)) b.name.clear();
    return false;
  }
  std::error_code ec;
  if (b.mode == FileDialogMode::Open) {
    if (!fs::exists(path, ec)) {
      b.error = path + ": no such file";
      return false;
    }
    pick(b, path);
    return true;
  }
  const std::string parent = fs::path(path).parent_path().string();
  if (!is_folder(parent)) {
    b.error = "cannot save " + path + ": no folder " + parent;
    return false;
  }
  // "walks" saves as "walks.space": the first extension of the filter when none is given.
  pick(b, file_browser_keeps(b.extensions, path) || b.extensions.empty() ? path
                                                                         : path + b.extensions[0]);
  return true;
}

bool file_browser_pick_folder(FileBrowser& b) {
  if (b.mode != FileDialogMode::Open || !b.pick_folders || !is_folder(b.folder)) return false;
  pick(b, b.folder);
  return true;
}

void file_browser_cancel(FileBrowser& b) {
  b.visible = false;
  b.chosen.clear();
  b.error.clear();
}

}  // namespace manimo::ui
