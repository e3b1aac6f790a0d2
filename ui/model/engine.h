// The seam between the editor and the motion engine (core/). The panels never call core
// directly: they call these hooks, so tests can drive every decision with a fake engine
// and the real one (make_core_engine) is a thin adapter over core/space*.h, core/bvh/bvh.h.
// Every hook returns errors as values; the editor shows them and keeps its state intact.
#pragma once
#include <array>
#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/base/result.h"
#include "core/motion/motion.h"
#include "core/space/space.h"
#include "core/space/synthesis.h"

namespace manimo::ui {

// The build panel edits core's SpaceParameters itself (no copy that could drift); the
// editor starts from these defaults (denser and quicker than `manimo build`'s).
inline SpaceParameters editor_default_parameters() {
  SpaceParameters p;
  p.samples = 1000;
  p.time_limit_s = 10.0;
  return p;
}

// What one plotted point is.
enum class PointKind : std::uint8_t { SourceClip, DenseSample };

// One point of the space's plot: its first two coordinates (y = 0 for a 1-D space; the
// full coordinates are SpaceView::coords). `label` indexes SpaceView::labels, -1 for none.
struct PlotPoint {
  double x = 0, y = 0;
  PointKind kind = PointKind::SourceClip;
  int label = -1;
};

// A per-point measured quantity for colouring: one component of a physical quantity
// (core/control/quantities.h: "wrist_end.y", "foot_clearance_left", ...).
struct QuantityColumn {
  std::string name;
  std::vector<double> values;  // one per SpaceView::points
  std::string unit;
  bool constant = false;  // it does not vary over the space (the colour list says so)
  // Its gradient on a lattice over the plot's first two axes: {x, y, dq/dx, dq/dy} each.
  std::vector<std::array<double, 4>> arrows;
};

// One of the space's two principal directions (on the first two axes), labelled with the
// quantity column it changes most (the paper's H/V and L/R).
struct SemanticAxis {
  double dx = 0, dy = 0;  // unit, pointing where `quantity` increases
  std::string quantity;
  double change_per_unit = 0;  // of the quantity, per space unit
};

// A source clip as the library and per-clip panel show it: core's SpaceClip (name, file,
// label, source frames, kept cycle, warp) and what preprocessing found about it.
struct ClipInfo : SpaceClip {
  double fps = 0;
  bool included = true;
  double period_s = 0;     // the cycle's period when one was cut (0: kept whole)
  bool reference = false;  // the medoid clip the others were warped to
};

// What the editor knows of a loaded space. Valid when points.size() == point_names.size()
// and every quantity column has one value per point. `coords` holds every point's full
// coordinates (row-major, points.size() x dims); empty: the space is the points' (x, y)
// (ui/model/plot_axes.h). `engine_data` is the engine's own space object (opaque here) that the
// hooks receive back.
struct SpaceView {
  std::string name;  // shown in the space switcher ("grabs")
  std::string file;  // the space file it came from, "" if built in this session
  std::vector<PlotPoint> points;
  int dims = 0;                // the space's dimension d, with coords
  std::vector<double> coords;  // points.size() x dims, row-major
  std::vector<std::string> point_names;
  std::vector<std::string> labels;
  std::vector<QuantityColumn> quantities;
  std::vector<SemanticAxis> directions;
  std::vector<ClipInfo> clips;
  std::vector<double> residual_variance;  // d = 1..5
  SpaceParameters params;
  std::vector<std::string> build_files;  // the inputs it was built from (for rebuild)
  int frames = 0;
  double frame_time_s = 1.0 / 30.0;
  double build_seconds = 0;
  // What reading the build's clips said: reader warnings ("FILE:LINE: ...") and decisions
  // (conversions, hierarchies left out), one line each; the editor shows them.
  std::vector<std::string> read_notes;
  std::shared_ptr<const void> engine_data;
};

// What solving for a target gives (Engine::solve_target): the point, its motion (with the
// exact correction applied when asked), the error left and before the correction, and
// whether the space reaches the target at all.
struct TargetSolveOutput {
  std::vector<double> point;  // one coordinate per dimension
  Motion motion;
  double error = 0, error_before = 0;  // in the target quantity's unit (cm)
  double max_joint_change_deg = 0;     // of the exact correction
  bool outside = false;
  std::array<double, 3> target_world{};  // the target in the motion's world space
  // The body frame's x and z axes in that world space (its y is the world's up): a world
  // move of the target is (d . x, d.y, d . z) in the body frame.
  std::array<double, 3> body_x_world{1, 0, 0}, body_z_world{0, 0, 1};
};

// A BVH file listed by the library panel.
struct LoadedClip {
  std::string name, file;
  int frames = 0;
  double fps = 0;
  int joints = 0;
  std::vector<std::string> notes;  // the reader's warnings and decisions, one line each
};

// What to build: BVH files (already expanded from folders) and parameters.
struct BuildRequest {
  std::string name;
  std::vector<std::string> files;
  SpaceParameters params = editor_default_parameters();
  bool activate = true;    // false: a background build (demo start-up) that becomes active
                           // only if no space is active when it finishes
  std::string cache_path;  // non-empty: the worker saves the built space there (a start-up cache)
  std::string open_path;   // non-empty: open this space file on the worker instead of building
                           // (a cached build; if it fails, the space is built after all)
  bool demo = false;       // one of the demo library's start-up spaces (for the `ready` log line)
};

using BuildProgressFn = std::function<void(double fraction, const std::string& stage)>;

// The engine hooks. Any hook may be empty; the editor then shows "not available".
// build_space runs on a worker thread: it must not touch the editor state, and should
// return early with an error when `cancel` becomes true.
struct Engine {
  std::function<Result<SpaceView>(const std::string& path)> open_space;
  std::function<Status(const SpaceView& space, const std::string& path)> save_space;
  std::function<Result<LoadedClip>(const std::string& bvh_path)> inspect_clip;
  std::function<Result<SpaceView>(const BuildRequest& request, const BuildProgressFn& progress,
                                  const std::atomic<bool>& cancel)>
      build_space;
  // Synthesis at a space point (one coordinate per dimension): core's SynthesisResult,
  // whose neighbours index SpaceView::points.
  std::function<Result<SynthesisResult>(const SpaceView& space, const std::vector<double>& point,
                                        int k)>
      synthesize;
  std::function<Result<Motion>(const SpaceView& space, int point)> sample_motion;
  std::function<Status(const std::string& path, const Motion& motion)> write_bvh;
  // Preprocessing alone (cycle cut and time warp per clip), for the per-clip panel. Runs
  // off the UI thread like build_space.
  std::function<Result<std::vector<ClipInfo>>(const std::vector<std::string>& files,
                                              const SpaceParameters& params)>
      preprocess_clips;
  // Solving for a target (`manimo solve`): `target` as --target takes it
  // ("wrist_end=-20,120,40"); `exact` adds the two-bone IK correction; k as synthesis.
  std::function<Result<TargetSolveOutput>(const SpaceView& space, const std::string& target,
                                          bool exact, int k)>
      solve_target;
};

}  // namespace manimo::ui
