// The editor's panels besides the plot, each drawing into the current ImGui window.
#pragma once
#include <string>
#include <vector>

#include "ui/actions/editor_state.h"
#include "ui/model/engine.h"

namespace manimo::ui {

void library_panel(EditorState& state, const Engine& engine);  // spaces, open, recent, clips
void clips_panel(EditorState& state,
                 const Engine& engine);  // per-clip include/preprocessing/rebuild
void build_panel(EditorState& state,
                 const Engine& engine);  // parameters, progress, residual variance
void export_panel(EditorState& state, const Engine& engine);  // BVH export, pins, grid, space file
void timeline_panel(EditorState& state);                      // play/pause, loop, speed, scrubber
void target_panel(EditorState& state, const Engine& engine);  // the wrist target row
// Row layout for the control rows: the next widget stays on this row when `width` px fit.
void same_line_if_fits(float width);
float checkbox_width(const char* label);
float button_width(const char* label);

void point_panel(EditorState& state, const Engine& engine);  // typed coordinates, k, plot options
void status_bar(EditorState& state);
// `text` shortened to fit `width_px` by replacing its middle with "...".
std::string elide_middle(const std::string& text, float width_px);
// A progress bar's text: "63%  STAGE", the stage's middle elided to fit `width_px`.
std::string progress_overlay(double fraction, const std::string& stage, float width_px);
// The status bar's text: the space shown (and its file), then the last message.
std::string status_text(const EditorState& state);
// ImGui 1.86's PlotLines takes a negative width literally (a frame -1 px wide that draws
// nothing), so the width is resolved here: `width` <= 0 means the available width plus it.
// Returns where the plot was drawn.
ScreenRect plot_lines(const char* id, const std::vector<float>& values, float lo, float hi,
                      float width, float height);
void help_overlay(EditorState& state);
// The Open / Save modal drawn from its plain state (ui/model/file_browser.h); the caller
// acts on FileBrowser::chosen.
void file_dialog(FileBrowser& browser);

}  // namespace manimo::ui
