// The editor's panels besides the plot, each drawing into the current ImGui window.
#pragma once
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
void point_panel(EditorState& state, const Engine& engine);   // typed coordinates, k, plot options
void status_bar(EditorState& state);
void help_overlay(EditorState& state);

}  // namespace manimo::ui
