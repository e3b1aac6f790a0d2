// Synthesis, preview, space switching, messages and typed coordinates.
#include "ui/actions/editor_actions.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>

namespace manimo::ui {

namespace fs = std::filesystem;

void editor_status(EditorState& state, const std::string& message) {
  state.messages.status = message;
}

void editor_note(EditorState& state, const std::string& message) {
  state.messages.notes.push_back(message);
  if (state.messages.notes.size() > 50) state.messages.notes.erase(state.messages.notes.begin());
  log_note(state.log, message);
}

void editor_error(EditorState& state, const std::string& message) {
  state.messages.errors.push_back(message);
  if (state.messages.errors.size() > 20) state.messages.errors.erase(state.messages.errors.begin());
  log_error(state.log, message);
}

Result<SynthesisResult> engine_synthesize(const Engine& engine, const SpaceView& space,
                                          const std::vector<double>& point, int k) {
  if (!engine.synthesize) return Error{"synthesis is not available in this build of the editor"};
  return engine.synthesize(space, point, k);
}

namespace {
// `point`: the full point; `at`: where the plot shows it.
bool synthesize_full(EditorState& state, const Engine& engine, const std::vector<double>& point,
                     Vec2d at, bool keep_phase) {
  LoadedSpace* space = active_space(state);
  if (!space) {
    editor_error(state, "no space is loaded: open a space file or build one from BVH clips");
    return false;
  }
  const bool finite =
      std::isfinite(at.x) && std::isfinite(at.y) &&
      std::all_of(point.begin(), point.end(), [](double c) { return std::isfinite(c); });
  if (!finite) {
    editor_error(state, "the point is not finite");
    return false;
  }
  if (!engine.synthesize) {
    editor_error(state, "synthesis is not available in this build of the editor");
    return false;
  }
  const int k = std::max(1, state.options.neighbors_k);
  const bool full = point.size() > 2;
  if (full)
    log_synthesize_point(state.log, point, k);
  else
    log_synthesize(state.log, at.x, at.y, k);
  ++state.synth.calls;
  Result<SynthesisResult> out = engine_synthesize(engine, space->view, point, k);
  if (!out) {
    editor_error(state, out.error());
    return false;
  }
  if (state.preview.is_default)
    editor_clear_preview(state);  // the user's own motion takes the view
  state.synth.active = true;
  state.synth.at = at;
  state.synth.point = point;
  state.synth.output = std::move(out.value());
  ++state.synth.motion_revision;
  space->has_point = true;
  space->last_point = at;
  space->last_coords = point;
  const Motion& m = state.synth.output.motion;
  playback_set_motion(state.playback, m.frame_count, m.frame_time_s,
                      space->view.params.cycle == CycleMode::Auto);
  if (!keep_phase) {
    state.playback.time_s = 0;
    state.playback.loops_completed = 0;
    state.playback.playing = true;
  }
  const std::string where = coordinates_text(full ? point : std::vector<double>{at.x, at.y});
  editor_status(state, "synthesised at " + where + " from " +
                           std::to_string(state.synth.output.neighbors.size()) + " samples" +
                           (state.synth.output.outside_data ? " (outside the data)" : ""));
  return true;
}
}  // namespace

bool editor_synthesize_at(EditorState& state, const Engine& engine, Vec2d at, bool keep_phase) {
  const LoadedSpace* space = active_space(state);
  if (!space) return synthesize_full(state, engine, {}, at, keep_phase);  // the error message
  return synthesize_full(state, engine, space_point_at(space->view, space->plot.axes, at), at,
                         keep_phase);
}

bool editor_synthesize_point(EditorState& state, const Engine& engine,
                             const std::vector<double>& point, bool keep_phase) {
  const LoadedSpace* space = active_space(state);
  if (space && static_cast<int>(point.size()) != space_dims(space->view)) {
    editor_error(state, "the point has " + std::to_string(point.size()) +
                            " coordinates; the space has " +
                            std::to_string(space_dims(space->view)) + " dimensions");
    return false;
  }
  const PlotAxes axes = space ? space->plot.axes : PlotAxes{};
  const Vec2d at = point.size() > 2
                       ? plot_position_of(point, axes)
                       : Vec2d{point.empty() ? 0.0 : point[0], point.size() > 1 ? point[1] : 0.0};
  return synthesize_full(state, engine, point, at, keep_phase);
}

bool editor_synthesize_pin(EditorState& state, const Engine& engine, const PinnedPoint& pin) {
  if (!pin.coords.empty()) return editor_synthesize_point(state, engine, pin.coords, false);
  return editor_synthesize_at(state, engine, pin.at, false);
}

void editor_set_plot_axes(EditorState& state, PlotAxes axes) {
  LoadedSpace* space = active_space(state);
  if (!space) return;
  axes = plot_axes_valid(axes, space_dims(space->view));
  if (axes == space->plot.axes) return;
  space->plot.axes = axes;
  space->plot.fitted = false;  // the projection's extent differs
  space->plot.hovered = -1;
  space->influence_radius.clear();
  if (state.synth.active && state.synth.point.size() > 2)
    state.synth.at = plot_position_of(state.synth.point, axes);
  if (space->last_coords.size() > 2) space->last_point = plot_position_of(space->last_coords, axes);
}

bool editor_preview_sample(EditorState& state, const Engine& engine, int point, bool user_action) {
  LoadedSpace* space = active_space(state);
  if (!space || point < 0 || point >= static_cast<int>(space->view.points.size())) return false;
  const std::string& name = space->view.point_names[point];
  if (user_action) log_preview(state.log, name);
  if (!engine.sample_motion) {
    editor_error(state, "preview is not available in this build of the editor");
    return false;
  }
  Result<Motion> m = engine.sample_motion(space->view, point);
  if (!m) {
    editor_error(state, m.error());
    return false;
  }
  state.preview.active = true;
  state.preview.point = point;
  state.preview.motion = std::move(m.value());
  ++state.preview.motion_revision;
  state.preview.is_default = !user_action;
  if (!state.synth.active) {  // nothing else plays: the preview drives playback
    playback_set_motion(state.playback, state.preview.motion.frame_count,
                        state.preview.motion.frame_time_s,
                        space->view.params.cycle == CycleMode::Auto);
    state.playback.playing = true;
  }
  if (user_action) editor_status(state, "previewing " + name);
  return true;
}

void editor_clear_preview(EditorState& state) { state.preview = PreviewState{}; }

void editor_set_active_space(EditorState& state, const Engine& engine, int index) {
  if (index < 0 || index >= static_cast<int>(state.spaces.size()) || index == state.active_space)
    return;
  state.active_space = index;
  state.synth = SynthesisState{};
  editor_clear_preview(state);
  state.playback = Playback{};
  state.want_reset_view = true;
  LoadedSpace& space = state.spaces[index];
  if (space.has_point) {
    if (space.last_coords.size() > 2)
      editor_synthesize_point(state, engine, std::vector<double>(space.last_coords), false);
    else
      editor_synthesize_at(state, engine, space.last_point, false);
  }
  editor_status(state, "space " + space.view.name);
}

bool editor_synthesize_typed(EditorState& state, const Engine& engine) {
  const LoadedSpace* space = active_space(state);
  const int d = space ? space_dims(space->view) : 2;
  if (d > 2) {
    std::vector<double> point;
    for (int a = 0; a < d; ++a) {
      const std::string text =
          a < static_cast<int>(state.typed_coords.size()) ? state.typed_coords[a] : std::string();
      char* end = nullptr;
      const double v = std::strtod(text.c_str(), &end);
      if (text.empty() || *end != '\0') {
        editor_error(state, "coordinates: type " + std::to_string(d) + " numbers, one per axis (" +
                                plot_axis_name(a) + " is not a number)");
        return false;
      }
      point.push_back(v);
    }
    return editor_synthesize_point(state, engine, point, false);
  }
  char* end_x = nullptr;
  char* end_y = nullptr;
  const double x = std::strtod(state.typed_x.c_str(), &end_x);
  const double y = std::strtod(state.typed_y.c_str(), &end_y);
  if (state.typed_x.empty() || state.typed_y.empty() || *end_x != '\0' || *end_y != '\0') {
    editor_error(state, "coordinates: type two numbers, e.g. x 0.25 and y -1.5");
    return false;
  }
  return editor_synthesize_at(state, engine, {x, y}, false);
}

}  // namespace manimo::ui
