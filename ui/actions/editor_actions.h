// The editor's decisions as plain functions on EditorState: what a click, a preview, a pin,
// an export, an open or a build does. Panels and shortcuts call these; tests call them
// directly too. Every failure becomes a message in the window and an `error` log line;
// the state stays as it was.
#pragma once
#include <string>
#include <vector>

#include "ui/actions/editor_state.h"
#include "ui/model/engine.h"

namespace manimo::ui {

void editor_status(EditorState& state, const std::string& message);
void editor_error(EditorState& state, const std::string& message);
// A reader's warning or decision about an input: shown in the status bar, logged as a note.
void editor_note(EditorState& state, const std::string& message);

// Synthesises at plot position `at` (space coordinates on the plotted axes) with the
// current k: at the full point space_point_at gives (ui/model/plot_axes.h: for d >= 3 the hidden
// coordinates are the nearest-in-projection sample's). `keep_phase`: keep the playback
// phase (drag, nudge); otherwise playback restarts from the beginning and plays.
bool editor_synthesize_at(EditorState& state, const Engine& engine, Vec2d at, bool keep_phase);
// Synthesises at a full space point (one coordinate per dimension: typed, pinned).
bool editor_synthesize_point(EditorState& state, const Engine& engine,
                             const std::vector<double>& point, bool keep_phase);
// Synthesises at a pin (its full point when it has one).
bool editor_synthesize_pin(EditorState& state, const Engine& engine, const PinnedPoint& pin);
// The engine's synthesis at a full point, or an error when the engine has none.
Result<SynthesisResult> engine_synthesize(const Engine& engine, const SpaceView& space,
                                          const std::vector<double>& point, int k);
// Shows other axes on the active space's plot (d >= 3): refits the plot and moves the
// marker to the synthesis point's place in the new projection.
void editor_set_plot_axes(EditorState& state, PlotAxes axes);
// Previews the sample (dense or source) at `point` of the active space.
// `user_action`: log it (`preview sample=NAME`); false for the editor's own default preview.
bool editor_preview_sample(EditorState& state, const Engine& engine, int point,
                           bool user_action = true);
void editor_clear_preview(EditorState& state);

void editor_set_active_space(EditorState& state, const Engine& engine, int index);

// Pins the current synthesis point under a generated name ("pin 1", ...).
void editor_pin_current(EditorState& state);
// Writes the current synthesised motion to `path` (atomic).
// Where an output named `name` goes: an absolute name as it is, a relative one in the export
// folder (settings.export_dir, shown in the Export tab; "" = the current directory), as an
// absolute path so the status bar and the log say exactly where the file is.
std::string editor_output_path(const EditorState& state, const std::string& name);
bool editor_export_current(EditorState& state, const Engine& engine, const std::string& path);
// Writes each selected pin to DIR/NAME.bvh; returns the number written.
int editor_export_pinned(EditorState& state, const Engine& engine, const std::string& dir);
// An n x m grid across the bounding box of the source clips: DIR/grid_R_C.bvh.
int editor_export_grid(EditorState& state, const Engine& engine, const std::string& dir, int n,
                       int m);
// The grid's plot positions, row-major (row = y from low to high), for tests and the panel:
// over the source clips' box in the projection `axes` (each is synthesised at the full
// point space_point_at gives).
std::vector<Vec2d> export_grid_points(const SpaceView& space, int n, int m, PlotAxes axes = {});
// Pins persist per space file when state.pins_path is set (ui/model/pin_store.h). Keys `space`
// by the file at `path` (read now) and, if `restore`, replaces its pins with the ones
// stored for exactly that file; returns how many were restored. A corrupt pins file is
// one error message and no pins.
int editor_attach_pins(EditorState& state, LoadedSpace& space, const std::string& path,
                       bool restore);
// Writes the pins of every keyed space whose pins changed since the last write. Each
// editor frame calls this (except while a text field has the keyboard, e.g. a pin being
// renamed), and the app once more at exit.
void editor_save_pins(EditorState& state);
// Turns a pin name into a safe file stem ("pin 1/a" -> "pin_1_a").
std::string file_stem_for(const std::string& name);

bool editor_save_space(EditorState& state, const Engine& engine, const std::string& path);
bool editor_open_space(EditorState& state, const Engine& engine, const std::string& path);
// True for a folder or a .bvh file (added as clips); anything else is opened as a space file.
bool path_is_bvh_input(const std::string& path);
// Opens one path the user gave: a demo library folder (with library.json: its spaces),
// BVH files or folders (library clips), or a space file.
void editor_open_path(EditorState& state, const Engine& engine, const std::string& path);
// Adds BVH files (and the .bvh files of folders) to the library list.
void editor_add_clips(EditorState& state, const Engine& engine, const std::string& path);
// The file dialog: Open (space files, clips, folders; Ctrl+O) starts in the folder of the
// last path opened, Save space as (.space) in the active space's folder.
void editor_show_open_dialog(EditorState& state);
void editor_show_save_dialog(EditorState& state);
// Acts on the dialog's pick, if there is one (opens the path or saves the space there).
void editor_take_file_choice(EditorState& state, const Engine& engine);

// Starts a build on a worker thread (refused while one runs).
bool editor_start_build(EditorState& state, const Engine& engine, BuildRequest request);
// Each plotted point's region of influence on the shown axes (half the distance to its
// nearest neighbour), cached in space.influence_radius until the points change.
const std::vector<double>& editor_influence_radii(LoadedSpace& space);
// The panel's parameters become the active space's (all of them, epsilon and passes too).
void editor_use_active_space_parameters(EditorState& state);
// Keeps the panel's parameters in the ranges the engine accepts (its own checks still apply).
void editor_clamp_build_parameters(SpaceParameters& p);
// The request to rebuild the active space from its included clips with the panel's params.
BuildRequest editor_rebuild_request(const EditorState& state);
// The request to build a new space from the library's loaded clips.
BuildRequest editor_library_build_request(const EditorState& state);
// Queues a background build (demo start-up): up to BuildPanelState::background_limit run
// at once beside the foreground build; their spaces appear in queue order.
void editor_queue_build(EditorState& state, BuildRequest request);
// Cancels the running build and drops the queue.
void editor_cancel_build(EditorState& state);
// Picks up a finished build: adds the space and makes it active (or shows the error);
// then starts the next queued build.
void editor_poll_build(EditorState& state, const Engine& engine);
// Blocks until every running job (builds, preprocessing) has finished; their results are
// published by the next poll. For tests and shutdown: the UI thread polls instead.
void editor_wait_for_running_jobs(EditorState& state);
// For quitting: cancels every job (builds, queued builds, preprocessing) and waits for the
// running ones, so no worker outlives the window, the engine or the state around it.
void editor_stop_jobs(EditorState& state);
// True while any build is running, queued or waiting to be published.
bool editor_builds_pending(const EditorState& state);

// Live re-embedding (the build panel's sliders). editor_live_change asks for the active space
// with `params` (its k, epsilon, lambda and samples): started now on a worker, or after the
// running one (see LiveRebuildState); false (with a message) when it cannot be done at all.
// editor_poll_live shows a finished one: the space is replaced in place (same name, no file
// until saved), the plot view and the pins stay where they are (pins are kept in memory,
// not persisted under the original file while the re-embedded space is shown), a previewed
// dense sample is dropped (its index means another sample now), and the synthesis point is
// synthesised again. A failure is one error line; the space shown stays. The sliders
// follow the active space when it changes otherwise (a switch, a rebuild).
bool editor_live_change(EditorState& state, const Engine& engine, const SpaceParameters& params);
void editor_poll_live(EditorState& state, const Engine& engine);
// Brings back the space as it was before its first live change (and its pins' file key).
bool editor_live_revert(EditorState& state, const Engine& engine);
bool editor_live_busy(const EditorState& state);  // a live job running or pending
// A full build of the active space at the sliders' values (they become the build panel's
// k, epsilon, lambda and N): new samples, as the re-embedding cannot make (a Rebuild).
bool editor_live_rebuild(EditorState& state, const Engine& engine);
// Prepares the active space for live changes on a worker, once per space (the build panel
// calls it every frame it shows the sliders), so the first change is as quick as the next.
void editor_live_prepare(EditorState& state, const Engine& engine);

// Strips (ui/actions/strip_actions.cpp): synthesises state.strip.count motions evenly from
// plot position `from` to `to` in the active space, shows them side by side and logs
// `strip from=X,Y to=X,Y count=N`. False (with the error shown) when there is no space or a
// synthesis fails; the previous strip then stays.
bool editor_make_strip(EditorState& state, const Engine& engine, Vec2d from, Vec2d to);
// Turns the 3D view to look along an axis; Front and Side also lay a strip out for that view
// (StripState::side_view).
void editor_view_preset(EditorState& state, render::ViewPreset preset);
// Hides the strip (a plain click in the plot does too): the view shows the synthesis again.
void editor_clear_strip(EditorState& state);
// Writes the strip's motions as DIR/strip_00.bvh, strip_01.bvh, ...; returns how many.
int editor_export_strip(EditorState& state, const Engine& engine, const std::string& dir);

// Starts preprocessing the active space's clip files (cycle and time warp per clip), and
// picks the result up when ready, filling the space's ClipInfo (matched by file).
bool editor_inspect_preprocessing(EditorState& state, const Engine& engine);
void editor_poll_preprocessing(EditorState& state);

// Applies typed coordinates (precise entry): typed_x, typed_y, or for d >= 3 typed_coords
// (one per axis). Errors (not numbers) become messages.
bool editor_synthesize_typed(EditorState& state, const Engine& engine);

}  // namespace manimo::ui
