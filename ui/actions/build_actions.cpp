// Builds (foreground and queued background ones) and the preprocessing inspection.
#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <limits>

#include "core/base/progress.h"
#include "core/space/resample.h"
#include "ui/actions/editor_actions.h"
#include "ui/actions/space_cache.h"
#include "ui/model/settings.h"

namespace manimo::ui {

namespace fs = std::filesystem;

namespace {
void finish_build(EditorState& state, const Engine& engine, const BuildRequest& request,
                  double seconds, Result<SpaceView>& result);

// Publishes the foreground job's result once its worker has finished; then drops the job.
void take_foreground_result(EditorState& state, const Engine& engine) {
  BuildPanelState& b = state.build;
  if (!b.job) return;
  if (std::optional<Result<SpaceView>> result = build_job_take_result(*b.job)) {
    const BuildRequest request = b.job->request;
    const double seconds = b.job->build_s;
    // Whatever a cancelled job returned (a cancel seen by the engine, or an error on its way
    // out), it ended because the user cancelled it.
    if (b.job->cancel && !result->ok()) *result = Error{kCancelledError};
    b.job.reset();
    finish_build(state, engine, request, seconds, *result);
  }
}
}  // namespace

bool editor_start_build(EditorState& state, const Engine& engine, BuildRequest request) {
  if (state.build.job && build_job_running(*state.build.job)) {
    editor_error(state, "a build is already running: wait for it or cancel it");
    return false;
  }
  take_foreground_result(state, engine);  // a finished, unpolled build is not lost
  if (request.files.size() < 3) {
    editor_error(state, "a space needs at least 3 clips (" + std::to_string(request.files.size()) +
                            " selected)");
    return false;
  }
  // A build of the user's clips is kept (the worker writes it), so closing loses nothing.
  if (!request.demo && request.open_path.empty() && request.cache_path.empty())
    request.cache_path = built_space_path(state.built_spaces_dir, request.name, std::time(nullptr));
  state.build.job = std::make_unique<BuildJob>();
  build_job_start(*state.build.job, engine, std::move(request));
  editor_status(state, "building...");
  return true;
}

void editor_use_active_space_parameters(EditorState& state) {
  if (const LoadedSpace* space = active_space(state)) state.build.params = space->view.params;
}

void editor_clamp_build_parameters(SpaceParameters& p) {
  p.dims = std::clamp(p.dims, 1, 5);
  p.neighbors = std::clamp(p.neighbors, 0, 200);
  p.epsilon = std::isfinite(p.epsilon) ? std::clamp(p.epsilon, 0.0, 1e9) : 0.0;
  p.samples = std::clamp(p.samples, 0, kMaxDenseSamples);
  p.lambda = std::clamp(p.lambda, 0.5, 3.0);
  p.time_limit_s = std::clamp(p.time_limit_s, 0.1, 3600.0);
  p.frames = std::clamp(p.frames, 0, 10000);
  p.passes = std::clamp(p.passes, 1, 100);
}

BuildRequest editor_rebuild_request(const EditorState& state) {
  BuildRequest req;
  req.params = state.build.params;
  const LoadedSpace* space = active_space(state);
  if (!space) return req;
  req.name = space->view.name;
  for (const ClipInfo& c : space->view.clips)
    if (c.included && !c.file.empty()) req.files.push_back(c.file);
  if (space->view.clips.empty()) req.files = space->view.build_files;
  return req;
}

BuildRequest editor_library_build_request(const EditorState& state) {
  BuildRequest req;
  req.params = state.build.params;
  req.name = state.build.name.empty() ? "space" : state.build.name;
  for (const LoadedClip& c : state.library.clips) req.files.push_back(c.file);
  return req;
}

void editor_queue_build(EditorState& state, BuildRequest request) {
  state.build.queue.push_back({state.build.next_sequence++, std::move(request)});
}

void editor_cancel_build(EditorState& state) {
  state.build.queue.clear();
  bool any = false;
  if (state.build.job && build_job_running(*state.build.job))
    state.build.job->cancel = true, any = true;
  for (auto& b : state.build.background) b.job->cancel = true, any = true;
  if (any) editor_status(state, "cancelling the build...");
}

namespace {
// What a rebuild keeps of the space it replaces: the clips left out stay listed (unticked,
// so they can be ticked again), a label keeps its index (hence its colour). Pins are
// dropped: their coordinates belong to the old embedding, not to this one.
void keep_across_rebuild(LoadedSpace& old, SpaceView& rebuilt) {
  for (const ClipInfo& c : old.view.clips) {
    const bool present = std::any_of(rebuilt.clips.begin(), rebuilt.clips.end(),
                                     [&](const ClipInfo& n) { return n.file == c.file; });
    if (!present && !c.included) rebuilt.clips.push_back(c);
  }
  std::vector<std::string> labels;
  for (const std::string& l : old.view.labels)
    if (std::find(rebuilt.labels.begin(), rebuilt.labels.end(), l) != rebuilt.labels.end())
      labels.push_back(l);
  for (const std::string& l : rebuilt.labels)
    if (std::find(labels.begin(), labels.end(), l) == labels.end()) labels.push_back(l);
  for (PlotPoint& p : rebuilt.points)
    if (p.label >= 0 && p.label < static_cast<int>(rebuilt.labels.size()))
      p.label = static_cast<int>(std::find(labels.begin(), labels.end(), rebuilt.labels[p.label]) -
                                 labels.begin());
  rebuilt.labels = std::move(labels);
  old.pins.clear();
}

// Adds (or, for a rebuild, replaces) the space a finished job produced, or shows its error.
void publish_build(EditorState& state, const Engine& engine, const BuildRequest& request,
                   double seconds, Result<SpaceView>& result) {
  if (!result.ok()) {
    // A cancel the user asked for is not a failure: a status line and a `cancel` log line.
    if (result.error() == kCancelledError) {
      log_cancel(state.log, request.name);
      editor_status(state, "build of " + request.name + " cancelled");
      return;
    }
    editor_error(state, "build failed: " + result.error());
    return;
  }
  // A build that worked makes the earlier build failures stale.
  std::vector<std::string>& errors = state.messages.errors;
  errors.erase(
      std::remove_if(errors.begin(), errors.end(),
                     [](const std::string& e) { return e.rfind("build failed:", 0) == 0; }),
      errors.end());
  SpaceView space = std::move(result.value());
  const bool opened = !request.open_path.empty();  // a cached space opened on the worker
  if (opened) {
    log_open(state.log, request.open_path);
    space.name = request.name;
    space.file.clear();  // Ctrl+S asks for the user's own path, not the cache's
    space.build_files = request.files;
    // A shipped space names its clips relative to its library: point them at the files here.
    for (ClipInfo& c : space.clips)
      for (const std::string& f : request.files)
        if (fs::path(f).stem().string() == c.name && fs::path(c.file).is_relative()) c.file = f;
  }
  if (space.name.empty()) space.name = request.name;
  if (space.build_files.empty()) space.build_files = request.files;
  for (const std::string& note : space.read_notes) editor_note(state, note);
  int samples = 0;
  for (const PlotPoint& p : space.points) samples += p.kind == PointKind::DenseSample;
  if (!opened) {
    space.build_seconds = seconds;
    log_build(state.log, samples, seconds);
    state.build.last_residual_variance = space.residual_variance;
    state.build.last_seconds = seconds;
  }
  // A rebuild replaces the space of the same name; a new build adds one.
  int index = -1;
  for (size_t i = 0; i < state.spaces.size(); ++i)
    if (state.spaces[i].view.name == space.name) index = static_cast<int>(i);
  const bool activate = request.activate || state.active_space < 0;
  if (index >= 0) {
    keep_across_rebuild(state.spaces[index], space);
    state.spaces[index].view = std::move(space);
    state.spaces[index].plot.fitted = false;
    state.spaces[index].influence_radius.clear();
    if (activate || index == state.active_space) {
      state.active_space = -1;  // force the switch logic (re-synthesise at the kept point)
      editor_set_active_space(state, engine, index);
    }
  } else {
    state.spaces.push_back({std::move(space), {}, {}, false, {}, {}});
    index = static_cast<int>(state.spaces.size()) - 1;
    if (activate) editor_set_active_space(state, engine, index);
  }
  // Pins persist with the file the space was opened from or cached to (the demo library's
  // start-up spaces); a rebuilt space is another space and starts unkeyed.
  LoadedSpace& loaded = state.spaces[index];
  loaded.pins_key = {};
  const std::string& pins_source = opened ? request.open_path : request.cache_path;
  std::error_code ec;
  if (!pins_source.empty() && fs::exists(pins_source, ec))
    editor_attach_pins(state, loaded, pins_source, /*restore=*/true);
  char buf[160];
  std::snprintf(buf, sizeof buf, "%s %s: %d samples in %.2f s", opened ? "opened" : "built",
                state.spaces[index].view.name.c_str(), samples, seconds);
  std::string status = buf;
  if (!opened && !request.demo && !request.cache_path.empty() && !state.built_spaces_dir.empty()) {
    if (fs::exists(request.cache_path, ec)) {
      settings_add_recent(state.settings, request.cache_path);
      prune_built_spaces(state.built_spaces_dir, kKeptBuiltSpaces);
      status += " (kept as " + request.cache_path + ")";
    } else {
      status += " (could not be kept in " + state.built_spaces_dir + ": save it with Ctrl+S)";
    }
  }
  editor_status(state, status);
}

void finish_build(EditorState& state, const Engine& engine, const BuildRequest& request,
                  double seconds, Result<SpaceView>& result) {
  publish_build(state, engine, request, seconds, result);
  BuildPanelState& b = state.build;
  if (!request.demo || b.demo_waiting <= 0) return;
  b.demo_ready += result.ok();
  if (--b.demo_waiting == 0)
    log_ready(
        state.log, b.demo_ready,
        std::chrono::duration<double>(std::chrono::steady_clock::now() - b.demo_started).count());
}
}  // namespace

void editor_poll_build(EditorState& state, const Engine& engine) {
  BuildPanelState& b = state.build;
  take_foreground_result(state, engine);
  // Background jobs finish in any order; their spaces are published in queue order, so the
  // demo's grabs come first however long the others take.
  for (size_t i = 0; i < b.background.size();) {
    if (std::optional<Result<SpaceView>> result = build_job_take_result(*b.background[i].job)) {
      if (b.background[i].job->cancel && !result->ok()) *result = Error{kCancelledError};
      b.parked.push_back({b.background[i].sequence, b.background[i].job->request,
                          b.background[i].job->build_s, std::move(*result)});
      b.background.erase(b.background.begin() + static_cast<long>(i));
    } else {
      ++i;
    }
  }
  // Publish the lowest sequence still outstanding (running, parked or queued) rather than
  // count up: a cancel drops queued sequences, and a counter would then wait for them forever.
  auto lowest_outstanding = [&b] {
    std::uint64_t lowest = std::numeric_limits<std::uint64_t>::max();
    for (const BackgroundBuild& x : b.background) lowest = std::min(lowest, x.sequence);
    for (const ParkedBuild& x : b.parked) lowest = std::min(lowest, x.sequence);
    for (const QueuedBuild& x : b.queue) lowest = std::min(lowest, x.sequence);
    return lowest;
  };
  for (bool published = true; published;) {
    published = false;
    const std::uint64_t lowest = lowest_outstanding();
    for (size_t i = 0; i < b.parked.size(); ++i) {
      if (b.parked[i].sequence != lowest) continue;
      ParkedBuild p = std::move(b.parked[i]);
      b.parked.erase(b.parked.begin() + static_cast<long>(i));
      if (!p.request.open_path.empty() && !p.result.ok()) {
        // A damaged file: try the user's cache next (when it was not the one that failed),
        // else build it after all, in the same place.
        std::error_code ec;
        const bool cache_next = !p.request.cache_path.empty() &&
                                p.request.open_path != p.request.cache_path &&
                                fs::exists(p.request.cache_path, ec);
        p.request.open_path = cache_next ? p.request.cache_path : std::string();
        b.queue.insert(b.queue.begin(), {p.sequence, std::move(p.request)});
        break;
      }
      finish_build(state, engine, p.request, p.seconds, p.result);
      published = true;
      break;
    }
  }
  while (static_cast<int>(b.background.size()) < std::max(1, b.background_limit) &&
         !b.queue.empty()) {
    QueuedBuild next = std::move(b.queue.front());
    b.queue.erase(b.queue.begin());
    BackgroundBuild job{next.sequence, std::make_unique<BuildJob>()};
    build_job_start(*job.job, engine, std::move(next.request));
    b.background.push_back(std::move(job));
  }
}

void editor_wait_for_running_jobs(EditorState& state) {
  if (state.build.job) job_wait<SpaceView>(*state.build.job);
  for (BackgroundBuild& b : state.build.background) job_wait<SpaceView>(*b.job);
  if (state.preprocessing.job) job_wait(*state.preprocessing.job);
}

void editor_stop_jobs(EditorState& state) {
  state.build.queue.clear();
  if (state.build.job) job_cancel(*state.build.job);
  for (BackgroundBuild& b : state.build.background) job_cancel(*b.job);
  if (state.preprocessing.job) job_cancel(*state.preprocessing.job);
  editor_wait_for_running_jobs(state);  // all asked first, so they stop side by side
}

bool editor_builds_pending(const EditorState& state) {
  return state.build.job || !state.build.background.empty() || !state.build.queue.empty() ||
         !state.build.parked.empty();
}

bool editor_inspect_preprocessing(EditorState& state, const Engine& engine) {
  LoadedSpace* space = active_space(state);
  if (!space) return false;
  if (state.preprocessing.job) return false;  // one at a time
  if (!engine.preprocess_clips) {
    editor_error(state, "preprocessing inspection is not available in this build of the editor");
    return false;
  }
  std::vector<std::string> files;
  for (const ClipInfo& c : space->view.clips)
    if (!c.file.empty()) files.push_back(c.file);
  if (files.empty()) files = space->view.build_files;
  if (files.empty()) {
    editor_error(state,
                 "this space does not name its clip files, so their preprocessing cannot be shown");
    return false;
  }
  state.preprocessing.space_name = space->view.name;
  state.preprocessing.job = std::make_unique<Job<std::vector<ClipInfo>>>();
  job_start<std::vector<ClipInfo>>(
      *state.preprocessing.job,
      [preprocess = engine.preprocess_clips, files = std::move(files),
       params = space->view.params](JobControl&) { return preprocess(files, params); });
  editor_status(state, "preprocessing the clips of " + space->view.name + "...");
  return true;
}

void editor_poll_preprocessing(EditorState& state) {
  if (!state.preprocessing.job) return;
  std::optional<Result<std::vector<ClipInfo>>> taken = job_take_result(*state.preprocessing.job);
  if (!taken) return;
  state.preprocessing.job.reset();
  Result<std::vector<ClipInfo>> r = std::move(*taken);
  if (!r) {
    editor_error(state, "preprocessing: " + r.error());
    return;
  }
  for (LoadedSpace& space : state.spaces) {
    if (space.view.name != state.preprocessing.space_name) continue;
    for (const ClipInfo& info : *r) {
      auto same = [&](const ClipInfo& c) { return c.file == info.file; };
      auto it = std::find_if(space.view.clips.begin(), space.view.clips.end(), same);
      if (it == space.view.clips.end()) {
        space.view.clips.push_back(info);
        continue;
      }
      const bool included = it->included;
      *it = info;
      it->included = included;
    }
  }
  editor_status(state,
                "preprocessing of " + state.preprocessing.space_name + " shown in the Clips tab");
}

}  // namespace manimo::ui
