// The editor's one entry point for the app: draw every panel for this frame and say what
// the skeleton view should show. The app owns the window, the ImGui context and backends
// and render/; the editor never calls GL.
//
// Per frame, the app does (the handshake of render/scene/scene.h):
//   1. backend NewFrame + ImGui::NewFrame();
//   2. SceneRequest req = editor_frame(state, engine, render::view_renderer_image(view), dt_s);
//      (the editor shows the image with ImGui, or adds state.view_draw where it goes, and
//      says what the view draws in req.view);
//   3. render::view_renderer_update(view, req.view) (view_renderer_draw for the image),
//      then ImGui::Render() + backend draw, which calls view_draw;
//   4. if req.screenshot_path is set, write the PNG and call editor_report_screenshot();
//      if req.quit, close. Dropped paths go to editor_open_paths().
#pragma once
#include <string>
#include <vector>

#include "ui/actions/editor_state.h"
#include "ui/actions/scene_request.h"
#include "ui/model/engine.h"

namespace manimo::ui {

// Call once after ImGui::CreateContext(): applies the persisted layout and options.
// `log_to_stdout`: the --log option.
void editor_init(EditorState& state, const Settings& settings, bool log_to_stdout);
// Before exit: collects window size (the app passes it), layout and options.
Settings editor_settings_for_save(EditorState& state, int window_width, int window_height);

// Draws all panels (inside the caller's ImGui frame), advances playback by dt_s, applies
// shortcuts, polls a running build, and returns what render/ and the app should do.
SceneRequest editor_frame(EditorState& state, const Engine& engine,
                          const render::ViewportImage& viewport, double dt_s);

// Opens paths given on the command line or dropped onto the window: space files are opened
// as spaces, BVH files and folders are added to the library. Errors become messages.
// Runs a command of the shortcut table (ui/model/shortcuts.h): the key handler and the menu
// both come here, so a key and its menu item cannot do different things.
void editor_run_command(EditorState& state, const Engine& engine, Command command);
// Answers the "overwrite?" question an export to an existing file asked.
void editor_confirm_overwrite(EditorState& state, const Engine& engine, bool overwrite);

void editor_open_paths(EditorState& state, const Engine& engine,
                       const std::vector<std::string>& paths);
// Adds an already-built space (e.g. the demo library) and makes it active if `activate`.
void editor_add_space(EditorState& state, SpaceView space, bool activate);
// The app wrote (or failed to write) the screenshot that req.screenshot_path asked for.
void editor_report_screenshot(EditorState& state, const std::string& path, const Status& written);

// For --bench-frames: a synthetic space of `points` points (a few source clips, the rest
// dense samples) with no engine data, so the plot can be measured full.
SpaceView make_benchmark_space(int points, std::uint64_t seed = 1);

}  // namespace manimo::ui
