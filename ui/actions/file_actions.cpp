// Opening and saving: space files, BVH clips and folders, demo library folders.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>

#include "core/bvh/clip_file.h"
#include "ui/actions/demo_library.h"
#include "ui/actions/editor_actions.h"

namespace manimo::ui {

namespace fs = std::filesystem;

bool editor_save_space(EditorState& state, const Engine& engine, const std::string& path) {
  LoadedSpace* space = active_space(state);
  if (!space) {
    editor_error(state, "no space to save");
    return false;
  }
  if (!engine.save_space) {
    editor_error(state, "saving spaces is not available in this build of the editor");
    return false;
  }
  const Status saved = engine.save_space(space->view, path);
  if (!saved) {
    editor_error(state, saved.error());
    return false;
  }
  space->view.file = path;
  editor_attach_pins(state, *space, path, /*restore=*/false);
  settings_add_recent(state.settings, path);
  log_save(state.log, path);
  editor_status(state, "wrote " + path);
  return true;
}

bool editor_open_space(EditorState& state, const Engine& engine, const std::string& path) {
  log_open(state.log, path);
  if (!engine.open_space) {
    editor_error(state, "opening spaces is not available in this build of the editor");
    return false;
  }
  Result<SpaceView> space = engine.open_space(path);
  if (!space) {
    editor_error(state, space.error());
    return false;
  }
  if (space->file.empty()) space->file = path;
  if (space->name.empty()) space->name = fs::path(path).stem().string();
  state.spaces.push_back({std::move(space.value()), {}, {}, false, {}, {}});
  const int restored = editor_attach_pins(state, state.spaces.back(), path, /*restore=*/true);
  editor_set_active_space(state, engine, static_cast<int>(state.spaces.size()) - 1);
  settings_add_recent(state.settings, path);
  editor_status(state, "opened " + path +
                           (restored == 0   ? ""
                            : restored == 1 ? " (1 pin restored)"
                                            : " (" + std::to_string(restored) + " pins restored)"));
  return true;
}

// A folder, or a clip in any format the engine reads (BVH, FBX, glTF, Collada).
bool path_is_bvh_input(const std::string& path) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) return true;
  return has_clip_extension(path);
}

void editor_open_path(EditorState& state, const Engine& engine, const std::string& path) {
  std::error_code ec;
  if (fs::is_directory(path, ec) && fs::exists(fs::path(path) / "library.json", ec))
    editor_open_demo(state, engine, path);  // a demo library: one space per group
  else if (path_is_bvh_input(path))
    editor_add_clips(state, engine, path);
  else
    editor_open_space(state, engine, path);
}

void editor_add_clips(EditorState& state, const Engine& engine, const std::string& path) {
  log_open(state.log, path);
  std::vector<std::string> files;
  std::error_code ec;
  if (fs::is_directory(path, ec)) {
    for (const auto& entry : fs::directory_iterator(path, ec))
      if (entry.is_regular_file() && has_clip_extension(entry.path().string()))
        files.push_back(entry.path().string());
    std::sort(files.begin(), files.end());
    if (files.empty()) {
      editor_error(state, path + ": the folder has no clip files (.bvh, .fbx, .gltf, .glb, .dae)");
      return;
    }
  } else {
    files.push_back(path);
  }
  int added = 0;
  for (const std::string& f : files) {
    if (std::any_of(state.library.clips.begin(), state.library.clips.end(),
                    [&](const LoadedClip& c) { return c.file == f; }))
      continue;
    if (!engine.inspect_clip) {
      editor_error(state, "reading BVH files is not available in this build of the editor");
      return;
    }
    Result<LoadedClip> clip = engine.inspect_clip(f);
    if (!clip) {
      state.library.errors.push_back(clip.error());
      editor_error(state, clip.error());
      continue;
    }
    for (const std::string& note : clip->notes) editor_note(state, note);
    state.library.clips.push_back(std::move(clip.value()));
    ++added;
  }
  settings_add_recent(state.settings, path);
  editor_status(state, "added " + std::to_string(added) + " clips from " + path);
}

namespace {
// The folder of `path` when it names one that exists ("" otherwise).
std::string existing_folder_of(const std::string& path) {
  if (path.empty()) return "";
  std::error_code ec;
  const fs::path p = fs::absolute(typed_path(path), ec);
  if (ec) return "";
  if (fs::is_directory(p, ec)) return p.string();
  const fs::path parent = p.parent_path();
  return fs::is_directory(parent, ec) ? parent.string() : "";
}

std::vector<std::string> openable_extensions() {
  return {".space", ".manimo", ".bvh", ".fbx", ".gltf", ".glb", ".dae"};
}
}  // namespace

void editor_show_open_dialog(EditorState& state) {
  std::string folder = existing_folder_of(state.library.path_input);
  if (folder.empty() && !state.settings.recent.empty())
    folder = existing_folder_of(state.settings.recent.front());
  state.file_purpose = FilePurpose::Open;
  file_browser_show(state.file_dialog, FileDialogMode::Open, "Open", folder, openable_extensions(),
                    /*pick_folders=*/true);
}

void editor_show_save_dialog(EditorState& state) {
  const LoadedSpace* space = active_space(state);
  std::string folder, name = "space.space";
  if (space) {
    name = (space->view.name.empty() ? std::string("space") : space->view.name) + ".space";
    folder = existing_folder_of(space->view.file);
  }
  if (folder.empty()) folder = existing_folder_of(editor_output_path(state, "."));
  state.file_purpose = FilePurpose::SaveSpace;
  file_browser_show(state.file_dialog, FileDialogMode::Save, "Save space as", folder, {".space"},
                    /*pick_folders=*/false, name);
}

void editor_take_file_choice(EditorState& state, const Engine& engine) {
  if (state.file_dialog.chosen.empty()) return;
  const std::string path = state.file_dialog.chosen;
  state.file_dialog.chosen.clear();
  if (state.file_purpose == FilePurpose::SaveSpace) {
    editor_save_space(state, engine, path);
  } else {
    state.library.path_input = path;
    editor_open_path(state, engine, path);
  }
}

}  // namespace manimo::ui
