// The editor's whole state as plain data: loaded spaces, the plot view, the synthesised
// and previewed motions, playback, pinned points, panel inputs, messages and the log.
// Panels read and change it; tests build one, feed input, and inspect it.
#pragma once
#include <chrono>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/base/parallel_for.h"
#include "core/motion/motion.h"
#include "core/motion/root_motion.h"
#include "render/scene/scene.h"
#include "ui/engine/build_job.h"
#include "ui/engine/job.h"
#include "ui/model/action_log.h"
#include "ui/model/blend_list.h"
#include "ui/model/engine.h"
#include "ui/model/file_browser.h"
#include "ui/model/pin_store.h"
#include "ui/model/playback.h"
#include "ui/model/plot_axes.h"
#include "ui/model/plot_view.h"
#include "ui/model/quantity_direction.h"
#include "ui/model/settings.h"
#include "ui/model/shortcuts.h"
#include "ui/model/target_state.h"

struct ImDrawList;
struct ImDrawCmd;

namespace manimo::ui {

enum class ColorMode { Kind, Label, Quantity };

// The plot of one space: its view and display options.
struct PlotState {
  PlotView view;
  PlotAxes axes;            // the projection shown (d >= 3; always {0, 1} for d <= 2)
  bool fitted = false;      // fit-to-data once the canvas size is known
  bool configured = false;  // the colour mode has been chosen for this space's data
  ColorMode color_mode = ColorMode::Label;
  int quantity = 0;              // index into SpaceView::quantities
  bool show_directions = false;  // gradient arrows of the colour quantity, principal directions
  bool show_dense = true;
  bool show_influence = false;        // each sample's region of influence (nearest-sample cells)
  int hovered = -1;                   // point under the mouse, -1 for none
  ScreenRect last_rect;               // the canvas rectangle of the last frame (for tests)
  bool axis_selectors_shown = false;  // the point panel drew the axis selectors last frame
  // Which way the colour quantity grows in the projection shown (ColorMode::Quantity), and
  // the axis labels as drawn last frame (horizontal, vertical).
  QuantityDirection quantity_direction;
  std::string axis_labels[2];
  // The synthesis' contributing samples drawn last frame (a line to each) and the weight
  // list's lines beside the marker.
  std::vector<BlendRow> blend;
  std::vector<std::string> blend_list;
};

// The space as it was before its first live re-embedding, and where its pins persisted:
// "Revert" brings them back (ui/actions/live_actions.cpp).
struct LiveOriginal {
  SpaceView view;
  SpaceFileKey pins_key;
  std::string pins_file;
};

// A space the user can switch to, with what the user did in it (kept across switches).
struct LoadedSpace {
  SpaceView view;
  PlotState plot;
  std::vector<PinnedPoint> pins;
  bool has_point = false;  // the last synthesis point, restored when switching back
  Vec2d last_point;
  std::vector<double> influence_radius;  // per point, half the distance to its nearest neighbour
  bool default_preview_done = false;     // the first source clip was shown on opening
  // The space file its pins persist under (ui/model/pin_store.h), valid while view.file is
  // still pins_file; empty key: not persisted. saved_pins: as last written (pins_unsaved:
  // write even if equal, e.g. after the space was saved to a new file).
  SpaceFileKey pins_key{};
  std::string pins_file{};
  std::vector<PinnedPoint> saved_pins{};
  bool pins_unsaved = false;
  std::vector<double> last_coords{};  // last_point's full coordinates (SynthesisState::point)
  std::shared_ptr<const LiveOriginal> live_original{};  // set while a live re-embedding is shown
};

// What the 3D view derives from one shown motion (the synthesised or the previewed one),
// kept between frames: fill_scene (ui/actions/scene_builder.h) recomputes it only when the motion's
// revision changes, instead of running forward kinematics over the whole clip every frame.
// Valid when `valid` and it was made for revision `motion_revision` of a motion with
// `frame_count` frames and `joint_count` joints.
struct MotionSceneCache {
  bool valid = false;
  std::uint64_t motion_revision = 0;
  // Also compared, so a motion replaced without a new revision is at least caught when its
  // size changes.
  int frame_count = 0, joint_count = 0;
  int root_joint = 0;          // moving_root_joint (the camera follows it)
  std::vector<bool> floating;  // translating_joints: drawn without a bone to their parent
  int wrist_joint = -1;        // right_wrist_joint, -1 for none
  Eigen::Vector3d cycle_displacement = Eigen::Vector3d::Zero();  // of root_joint, cm
  double side_by_side_offset_cm = 1;
  bool has_tracks = false;  // trails are sampled the first time they are shown
  RootWristTracks tracks;   // world positions without the display offset
  int refreshes = 0;        // times anything was recomputed (tests count them)
};

// The motion synthesised at the plot point.
struct SynthesisState {
  bool active = false;
  Vec2d at;  // where the plot shows it: space coordinates on the plotted axes
  // The full point the engine received: d coordinates ({x, y} for a view without coords).
  std::vector<double> point;
  SynthesisResult output;
  int calls = 0;  // synthesis calls so far (tests count them)
  // Bumped whenever output.motion is replaced; `scene` caches what the view derives from it.
  std::uint64_t motion_revision = 0;
  MotionSceneCache scene;
};

// The sample previewed with right-click.
struct PreviewState {
  bool active = false;
  int point = -1;
  Motion motion;
  bool is_default = false;  // the editor's opening preview: replaced by the first synthesis
  // Bumped whenever `motion` is replaced; `scene` caches what the view derives from it.
  std::uint64_t motion_revision = 0;
  MotionSceneCache scene;
};

// A strip of motions along a line of the plot (shift-drag, the paper's Figs. 9-11): `count`
// syntheses evenly from `from` to `to` (plot positions, both ends included), shown side by
// side in the 3D view and exported together.
struct StripState {
  bool active = false;    // motions are made and shown
  bool dragging = false;  // a shift-drag is drawing the line: `to` follows the mouse
  Vec2d from, to;
  int count = 5;
  // The paper's side views (Fig. 11): each figure seen from the side, the row along -Z
  // (screen right from the Side camera) instead of +X. Key 3 turns it on, 1 off.
  bool side_view = false;
  std::vector<std::vector<double>> points;  // the full point of each motion
  std::vector<Motion> motions;
  std::vector<MotionSceneCache> scene;  // what the view derives from each motion
  std::uint64_t revision = 0;           // bumped whenever the motions are replaced
};

struct LibraryState {
  std::string path_input;
  std::vector<LoadedClip> clips;
  std::vector<std::string> errors;  // load errors, one line each
};

// Background builds (the demo at start-up): queued, running, and finished but waiting for
// an earlier one, so spaces are added in the order they were queued.
struct QueuedBuild {
  std::uint64_t sequence = 0;
  BuildRequest request;
};
struct BackgroundBuild {
  std::uint64_t sequence = 0;
  std::unique_ptr<BuildJob> job;
};
struct ParkedBuild {
  std::uint64_t sequence = 0;
  BuildRequest request;
  double seconds = 0;
  Result<SpaceView> result;
};

struct BuildPanelState {
  SpaceParameters params = editor_default_parameters();
  std::string name = "space";
  std::unique_ptr<BuildJob> job;  // the build the user started (Build panel, Rebuild)
  std::vector<QueuedBuild> queue;
  std::vector<BackgroundBuild> background;
  std::vector<ParkedBuild> parked;
  std::uint64_t next_sequence = 0;  // queue order: results publish lowest outstanding first
  int background_limit = default_thread_count();  // background builds at once: one a core
  std::vector<double> last_residual_variance;
  double last_seconds = 0;
  // The demo library's start-up spaces still to come, and how many arrived (editor_open_demo).
  int demo_waiting = 0, demo_ready = 0;
  std::chrono::steady_clock::time_point demo_started;
};

// Live re-embedding of the active space (the build panel's k, lambda and N sliders;
// ui/actions/live_actions.cpp): one job at a time. Changes made while it runs coalesce into
// one pending request (the latest values), started when it finishes; a job that has run
// longer than kLiveStaleAfterS when a newer change comes is cancelled instead.
struct LiveRebuildState {
  SpaceParameters params = editor_default_parameters();  // the sliders' values
  const void* synced_to = nullptr;  // engine data of the view the sliders were last set from
  std::unique_ptr<Job<SpaceView>> job;
  std::string job_space;               // the name of the space it re-embeds
  const LiveSlot* job_slot = nullptr;  // and its live slot (a rebuilt space has another)
  // Bumped by Revert: a job started before it is dropped when it finishes (not waited for).
  std::uint64_t generation = 0, job_generation = 0;
  SpaceParameters job_params;
  std::chrono::steady_clock::time_point job_changed_at, job_started_at;
  bool has_pending = false;
  SpaceParameters pending;
  std::chrono::steady_clock::time_point pending_changed_at;
  std::string error;           // the last failure, one line ("" after a success)
  int updates = 0;             // re-embedded spaces shown so far
  double last_latency_s = 0;   // from the slider change to the new plot, for the last one shown
  ScreenRect slider_rects[3];  // k, lambda, N as drawn last frame (for tests)
  // Preparing the shown space ahead of the first change (editor_live_prepare), once a slot.
  std::unique_ptr<Job<bool>> prepare_job;
  const LiveSlot* prepare_asked = nullptr;
};
constexpr double kLiveStaleAfterS = 0.15;

// The per-clip panel's preprocessing inspection, computed off the UI thread.
struct PreprocessView {
  std::unique_ptr<Job<std::vector<ClipInfo>>> job;  // null when none is pending
  std::string space_name;                           // the space whose clips it describes
};

struct ExportState {
  std::string path = "synth.bvh";
  std::string pinned_dir = "pinned";
  std::string grid_dir = "grid";
  std::string strip_dir = "strip";
  int grid_n = 3, grid_m = 3;
  std::string space_path = "space.manimo";
  std::string overwrite_pending;  // an export path that exists: the editor asks first
};

// Messages shown in the window: the status bar (last success) and errors (dismissable).
struct Messages {
  std::string status;
  std::vector<std::string> errors;
  std::vector<std::string> notes;  // what readers warned about (not errors), newest last
};

struct EditorOptions {
  bool show_help = false;
  bool show_trails = true;
  bool show_ghost = false;  // draw the previewed sample as a ghost over the synthesis
  bool show_legend = true;  // the plot's legend (auto-placed in the emptiest corner)
  bool follow_root = true;
  bool side_by_side = true;  // preview beside the synthesis (offset along +X)
  int neighbors_k = 4;
  // On opening a space, show its first source clip (as a preview, not logged: it is not a
  // user action) so the view is never empty.
  bool preview_on_open = true;
};

// What the file dialog's pick is for.
enum class FilePurpose { Open, SaveSpace };

struct EditorState {
  std::vector<LoadedSpace> spaces;
  int active_space = -1;
  SynthesisState synth;
  StripState strip;
  TargetState target;  // the wrist target (ui/model/target_state.h)
  PreviewState preview;
  Playback playback;
  LibraryState library;
  BuildPanelState build;
  LiveRebuildState live;
  PreprocessView preprocessing;
  ExportState exporting;
  Messages messages;
  EditorOptions options;
  ActionLog log;
  Settings settings;
  std::string pins_path;         // pins.json (ui/model/pin_store.h); "" = pins are not persisted
  std::string built_spaces_dir;  // ui/actions/space_cache.h: where builds are kept; "" = not kept
  KeyCodes keys;
  bool plot_focused = false;
  std::string typed_x, typed_y;           // precise entry fields
  std::vector<std::string> typed_coords;  // precise entry for d >= 3: one field per axis
  int typed_shows_call = 0;               // the synthesis (SynthesisState::calls) they show
  // One-shot requests collected during the frame, handed to the app in the SceneRequest.
  bool want_frame_character = false;
  bool want_reset_view = false;
  render::ViewPreset want_view_preset = render::ViewPreset::None;  // keys 1 / 3 / 7
  std::string want_screenshot_path;
  bool want_quit = false;
  bool want_open_field = false;  // show the Library tab and focus its path field
  FileBrowser file_dialog;       // Open (Ctrl+O) and Save space as (ui/model/file_browser.h)
  FilePurpose file_purpose = FilePurpose::Open;
  // The display size the panel layout was made for: when the window is resized, the
  // default layout is applied again at the new size (otherwise the user's layout stays).
  float layout_width = 0, layout_height = 0;
  // Drag-synthesis bookkeeping: the plot point of the last synthesis in this drag.
  bool dragging_synthesis = false;
  // Where the small line plots were last drawn (screen pixels), so tests see their size.
  ScreenRect residual_plot_rect, warp_plot_rect;
  // The status bar's progress bar as last drawn, and the text in it (tests check it fits).
  ScreenRect progress_rect;
  std::string progress_text;
  // Set by the app, which owns the GL backend: an ImGui draw callback (ImDrawCallback) that
  // turns blending off for the 3D view's image, which is opaque (render/ keeps alpha 1), so a
  // software rasteriser does not blend all of its pixels every frame. Null: drawn blended.
  void (*opaque_image_begin)(const ImDrawList*, const ImDrawCmd*) = nullptr;
  // Set by the app when it draws the 3D view straight into the window: an ImGui draw callback
  // (ImDrawCallback, called with view_draw_data) that paints every pixel of its command's
  // clip rectangle with the view. The ui adds it where the image would go, clipped to the
  // view's rectangle, instead of the image. Null: the ui shows the view's texture.
  void (*view_draw)(const ImDrawList*, const ImDrawCmd*) = nullptr;
  void* view_draw_data = nullptr;
};

LoadedSpace* active_space(EditorState& state);
const LoadedSpace* active_space(const EditorState& state);

}  // namespace manimo::ui
