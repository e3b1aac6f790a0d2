#include "ui/actions/target_actions.h"

#include <cstdio>

#include "ui/actions/editor_actions.h"

namespace manimo::ui {

bool editor_solve_target(EditorState& state, const Engine& engine) {
  TargetState& t = state.target;
  LoadedSpace* space =
      state.active_space >= 0 && state.active_space < static_cast<int>(state.spaces.size())
          ? &state.spaces[state.active_space]
          : nullptr;
  if (!space) {
    editor_error(state, "no space is loaded: open a space file or build one from BVH clips");
    return false;
  }
  if (!engine.solve_target) {
    editor_error(state, "solving for a target is not available in this build of the editor");
    return false;
  }
  const std::string text = target_text(t);
  ++t.solves;
  Result<TargetSolveOutput> r =
      engine.solve_target(space->view, text, t.exact, std::max(1, state.options.neighbors_k));
  if (!r) {
    editor_error(state, r.error());
    return false;
  }
  // Shown like a clicked point (keeping the playback phase while the target is dragged),
  // then with the solved motion, which the exact correction may have changed.
  if (!editor_synthesize_point(state, engine, r->point, t.solved)) return false;
  state.synth.output.motion = std::move(r->motion);
  ++state.synth.motion_revision;
  t.solved = true;
  t.text = text;
  t.point = r->point;
  t.error_cm = r->error;
  t.error_before_cm = r->error_before;
  t.max_joint_change_deg = r->max_joint_change_deg;
  t.outside = r->outside;
  t.world = r->target_world;
  t.body_x_world = r->body_x_world;
  t.body_z_world = r->body_z_world;
  std::string point;
  for (size_t i = 0; i < r->point.size(); ++i) point += (i ? "," : "") + log_number(r->point[i]);
  log_line(state.log,
           "solve target=" + text + " point=" + point + " error=" + log_number(r->error));
  char status[160];
  if (t.exact)
    std::snprintf(status, sizeof status,
                  "target %s: error %.2f cm (%.2f cm before the arm correction, largest joint "
                  "change %.1f deg)%s",
                  text.c_str(), r->error, r->error_before, r->max_joint_change_deg,
                  r->outside ? "; outside what the space reaches" : "");
  else
    std::snprintf(status, sizeof status, "target %s: error %.2f cm%s", text.c_str(), r->error,
                  r->outside ? " (outside what the space reaches)" : "");
  editor_status(state, status);
  return true;
}

}  // namespace manimo::ui
