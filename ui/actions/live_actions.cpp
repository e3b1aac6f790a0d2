// Live re-embedding of the active space while the build panel's sliders move.
#include <algorithm>
#include <chrono>
#include <cstdio>

#include "core/base/progress.h"
#include "ui/actions/editor_actions.h"

namespace manimo::ui {

namespace {

using Clock = std::chrono::steady_clock;
double seconds_between(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

constexpr const char* kLiveErrorPrefix = "live re-embedding: ";

void drop_live_errors(EditorState& state) {
  std::vector<std::string>& errors = state.messages.errors;
  errors.erase(
      std::remove_if(errors.begin(), errors.end(),
                     [](const std::string& e) { return e.rfind(kLiveErrorPrefix, 0) == 0; }),
      errors.end());
}

// The sliders take the active space's parameters when it is another space than they were
// last set from (a switch, a rebuild, an open).
void sync_sliders(EditorState& state) {
  const LoadedSpace* space = active_space(state);
  const void* data = space ? space->view.engine_data.get() : nullptr;
  if (!space || data == state.live.synced_to) return;
  state.live.params = space->view.params;
  state.live.synced_to = data;
  state.live.error.clear();
}

void start_job(EditorState& state, const Engine& engine, LoadedSpace& space,
               const SpaceParameters& params, Clock::time_point changed_at) {
  LiveRebuildState& live = state.live;
  if (!space.view.live) space.view.live = std::make_shared<LiveSlot>();
  live.job = std::make_unique<Job<SpaceView>>();
  live.job_space = space.view.name;
  live.job_slot = space.view.live.get();
  live.job_generation = live.generation;
  live.job_params = params;
  live.job_changed_at = changed_at;
  live.job_started_at = Clock::now();
  job_start<SpaceView>(*live.job,
                       [hook = engine.live_reembed, view = space.view, params](JobControl& control)
                           -> Result<SpaceView> { return hook(view, params, control.cancel); });
}

void show_result(EditorState& state, const Engine& engine, LoadedSpace& space, SpaceView result,
                 const SpaceParameters& params, Clock::time_point changed_at) {
  LiveRebuildState& live = state.live;
  if (!space.live_original)
    space.live_original = std::make_shared<const LiveOriginal>(
        LiveOriginal{space.view, space.pins_key, space.pins_file});
  // The same clips, as the editor knows them (resolved files, included flags, preprocessing).
  result.name = space.view.name;
  result.file.clear();
  result.build_files = space.view.build_files;
  result.clips = space.view.clips;
  space.view = std::move(result);
  space.pins_key = {};
  space.pins_file.clear();
  space.influence_radius.clear();
  space.plot.hovered = -1;
  int clips = 0;
  for (const PlotPoint& p : space.view.points) clips += p.kind == PointKind::SourceClip;
  if (state.preview.active && state.preview.point >= clips) editor_clear_preview(state);
  live.synced_to = space.view.engine_data.get();
  live.error.clear();
  drop_live_errors(state);
  ++live.updates;
  live.last_latency_s = seconds_between(changed_at, Clock::now());
  if (state.synth.active && !state.synth.point.empty())
    editor_synthesize_point(state, engine, std::vector<double>(state.synth.point), true);
  char line[200];
  std::snprintf(line, sizeof line, "reembed neighbors=%d lambda=%.3g samples=%d seconds=%.3f",
                params.neighbors, params.lambda, params.samples, live.last_latency_s);
  log_line(state.log, line);
  std::snprintf(line, sizeof line, "re-embedded %s: %zu samples in %.0f ms",
                space.view.name.c_str(), space.view.points.size(), 1e3 * live.last_latency_s);
  editor_status(state, line);
}

}  // namespace

void editor_live_prepare(EditorState& state, const Engine& engine) {
  LiveRebuildState& live = state.live;
  if (live.prepare_job && job_running(*live.prepare_job)) return;
  if (live.prepare_job) {
    // A failure is said again, as an error line, by the first change that meets it.
    (void)job_take_result(*live.prepare_job);
    live.prepare_job.reset();
  }
  LoadedSpace* space = active_space(state);
  if (!space || !engine.live_prepare) return;
  if (!space->view.live) space->view.live = std::make_shared<LiveSlot>();
  if (live.prepare_asked == space->view.live.get()) return;
  live.prepare_asked = space->view.live.get();
  live.prepare_job = std::make_unique<Job<bool>>();
  job_start<bool>(
      *live.prepare_job,
      [hook = engine.live_prepare, view = space->view](JobControl& control) -> Result<bool> {
        lower_current_thread_priority();  // the user may not touch the sliders
        Status s = hook(view, control.cancel);
        if (!s) return Error{s.error()};
        return true;
      });
}

bool editor_live_rebuild(EditorState& state, const Engine& engine) {
  if (!active_space(state)) return false;
  SpaceParameters& b = state.build.params;
  const SpaceParameters& p = state.live.params;
  b.neighbors = p.neighbors, b.epsilon = p.epsilon, b.lambda = p.lambda, b.samples = p.samples;
  return editor_start_build(state, engine, editor_rebuild_request(state));
}

bool editor_live_busy(const EditorState& state) {
  return state.live.job != nullptr || state.live.has_pending;
}

bool editor_live_change(EditorState& state, const Engine& engine, const SpaceParameters& params) {
  LoadedSpace* space = active_space(state);
  if (!space) return false;
  if (!engine.live_reembed) {
    editor_error(state, "live re-embedding is not available in this build of the editor");
    return false;
  }
  sync_sliders(state);
  LiveRebuildState& live = state.live;
  live.params = params;
  const Clock::time_point now = Clock::now();
  if (live.job && !job_running(*live.job)) editor_poll_live(state, engine);  // show it first
  if (live.job) {  // running (or the pending one the poll just started)
    live.has_pending = true;
    live.pending = params;
    live.pending_changed_at = now;
    if (seconds_between(live.job_started_at, now) > kLiveStaleAfterS) job_cancel(*live.job);
    return true;
  }
  start_job(state, engine, *active_space(state), params, now);
  return true;
}

void editor_poll_live(EditorState& state, const Engine& engine) {
  sync_sliders(state);
  LiveRebuildState& live = state.live;
  if (!live.job) return;
  std::optional<Result<SpaceView>> result = job_take_result(*live.job);
  if (!result) return;
  const bool cancelled = live.job->cancel;
  const std::string name = live.job_space;
  const LiveSlot* slot = live.job_slot;
  const bool reverted = live.job_generation != live.generation;
  const SpaceParameters params = live.job_params;
  const Clock::time_point changed_at = live.job_changed_at;
  live.job.reset();
  LoadedSpace* space = active_space(state);
  // Still the space it started from (a rebuild of the same name has another slot).
  const bool current =
      !reverted && space && space->view.name == name && space->view.live.get() == slot;
  if (current && result->ok()) {
    show_result(state, engine, *space, std::move(result->value()), params, changed_at);
  } else if (current && !cancelled && result->error() != kCancelledError) {
    live.error = result->error();
    drop_live_errors(state);
    editor_error(state, kLiveErrorPrefix + result->error());
  }
  if (live.has_pending) {
    live.has_pending = false;
    if (current) start_job(state, engine, *space, live.pending, live.pending_changed_at);
  }
}

bool editor_live_revert(EditorState& state, const Engine& engine) {
  LoadedSpace* space = active_space(state);
  if (!space || !space->live_original) return false;
  LiveRebuildState& live = state.live;
  live.has_pending = false;
  if (live.job) job_cancel(*live.job);  // not waited for: its result is dropped (generation)
  ++live.generation;
  const LiveOriginal original = *space->live_original;
  space->live_original.reset();
  space->view = original.view;
  space->pins_key = original.pins_key;
  space->pins_file = original.pins_file;
  space->pins_unsaved = !space->pins_key.path.empty();  // pins changed meanwhile are written
  space->influence_radius.clear();
  space->plot.hovered = -1;
  int clips = 0;
  for (const PlotPoint& p : space->view.points) clips += p.kind == PointKind::SourceClip;
  if (state.preview.active && state.preview.point >= clips) editor_clear_preview(state);
  live.params = space->view.params;
  live.synced_to = space->view.engine_data.get();
  live.error.clear();
  drop_live_errors(state);
  if (state.synth.active && !state.synth.point.empty())
    editor_synthesize_point(state, engine, std::vector<double>(state.synth.point), true);
  editor_status(state, "back to " + space->view.name + " as built");
  return true;
}

}  // namespace manimo::ui
