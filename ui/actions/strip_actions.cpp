// Strips of motions along a line of the plot (shift-drag): made, cleared, exported.
#include <algorithm>
#include <filesystem>
#include <string>

#include "core/control/semantic_directions.h"
#include "ui/actions/editor_actions.h"

namespace manimo::ui {

namespace fs = std::filesystem;

namespace {
constexpr int kMaxStripMotions = 50;  // side by side in one view; `manimo strip` goes further
}  // namespace

bool editor_make_strip(EditorState& state, const Engine& engine, Vec2d from, Vec2d to) {
  const LoadedSpace* space = active_space(state);
  if (!space) {
    editor_error(state, "no space is loaded");
    return false;
  }
  const int count = std::clamp(state.strip.count, 2, kMaxStripMotions);
  std::vector<std::vector<double>> points;
  std::vector<Motion> motions;
  // The line's points as `manimo strip` takes them, in the plotted plane.
  for (const Eigen::VectorXd& at :
       strip_points(Eigen::Vector2d(from.x, from.y), Eigen::Vector2d(to.x, to.y), count)) {
    std::vector<double> point = space_point_at(space->view, space->plot.axes, {at[0], at[1]});
    Result<SynthesisResult> r =
        engine_synthesize(engine, space->view, point, std::max(1, state.options.neighbors_k));
    if (!r) {
      editor_error(state, "strip: " + r.error());
      return false;
    }
    points.push_back(std::move(point));
    motions.push_back(std::move(r.value().motion));
  }
  StripState& s = state.strip;
  s.active = true;
  s.count = count;
  s.from = from, s.to = to;
  s.points = std::move(points);
  s.motions = std::move(motions);
  s.scene.assign(s.motions.size(), MotionSceneCache{});
  ++s.revision;
  // They play together, from the start, as one synthesis would.
  playback_set_motion(state.playback, s.motions[0].frame_count, s.motions[0].frame_time_s,
                      space->view.params.cycle == CycleMode::Auto);
  state.playback.playing = true;
  log_line(state.log, "strip from=" + log_number(from.x) + "," + log_number(from.y) +
                          " to=" + log_number(to.x) + "," + log_number(to.y) +
                          " count=" + std::to_string(count));
  editor_status(state, "strip of " + std::to_string(count) +
                           " motions side by side (Export writes them all; a click hides it)");
  return true;
}

void editor_clear_strip(EditorState& state) {
  StripState& s = state.strip;
  if (!s.active && !s.dragging) return;
  s.active = s.dragging = false;
  s.points.clear();
  s.motions.clear();
  s.scene.clear();
  ++s.revision;
}

void editor_view_preset(EditorState& state, render::ViewPreset preset) {
  static const char* const names[] = {"none", "front", "side", "top"};
  log_line(state.log, std::string("view ") + names[static_cast<int>(preset)] +
                          (state.strip.active ? " strip" : ""));
  state.want_view_preset = preset;
  if (preset == render::ViewPreset::Front) state.strip.side_view = false;
  if (preset == render::ViewPreset::Side) state.strip.side_view = true;
}

}  // namespace manimo::ui
