#include "ui/engine/engine_core.h"

#include <algorithm>
#include <filesystem>
#include <map>

#include "core/bvh/bvh.h"
#include "core/bvh/clip_file.h"
#include "core/bvh/clip_inputs.h"
#include "core/motion/body_joints.h"
#include "core/motion/kinematics.h"
#include "core/prep/preprocess.h"
#include "core/space/live_reembed.h"
#include "core/space/space_builder.h"
#include "core/space/space_file.h"
#include "core/space/synthesis.h"
#include "ui/engine/engine_control.h"

namespace manimo::ui {

namespace {
const Space* core_space(const SpaceView& view) {
  return static_cast<const Space*>(view.engine_data.get());
}

// The clip a dense sample mostly comes from (follow the heaviest source down to a clip).
int dominant_clip(const Space& s, int sample) {
  while (sample >= s.clip_count()) {
    const SampleRecipe& r = s.recipes[sample - s.clip_count()];
    if (r.sources.empty()) return -1;
    sample = r.sources[std::max_element(r.weights.begin(), r.weights.end()) - r.weights.begin()];
  }
  return sample;
}

}  // namespace

SpaceView make_space_view(std::shared_ptr<const Space> space, const std::string& name) {
  SpaceView v;
  const Space& s = *space;
  v.name = name;
  v.frames = s.frames;
  v.frame_time_s = s.frame_time_s;
  v.params = s.parameters;
  v.residual_variance = s.residual_variance;
  std::map<std::string, int> label_index;
  for (const SpaceClip& c : s.clips)
    if (!c.label.empty() && !label_index.count(c.label)) {
      label_index[c.label] = static_cast<int>(v.labels.size());
      v.labels.push_back(c.label);
    }
  const int n = s.sample_count();
  v.dims = static_cast<int>(s.coords.cols());
  v.coords.reserve(static_cast<size_t>(n) * v.dims);
  for (int i = 0; i < n; ++i) {
    for (int a = 0; a < v.dims; ++a) v.coords.push_back(s.coords(i, a));
    PlotPoint p;
    p.x = s.coords(i, 0);
    p.y = s.coords.cols() > 1 ? s.coords(i, 1) : 0.0;
    p.kind = i < s.clip_count() ? PointKind::SourceClip : PointKind::DenseSample;
    const int clip = dominant_clip(s, i);
    if (clip >= 0 && !s.clips[clip].label.empty()) p.label = label_index[s.clips[clip].label];
    v.points.push_back(p);
    v.point_names.push_back(i < s.clip_count() ? s.clips[i].name : "sample " + std::to_string(i));
  }
  add_control_view(s, v);  // the physical quantities, their gradients, the semantic directions
  for (const SpaceClip& c : s.clips) {
    ClipInfo info;
    static_cast<SpaceClip&>(info) = c;
    // The space keeps the kept cycle, not the source length or the warp: those stay 0 / empty.
    info.fps = s.frame_time_s > 0 ? 1.0 / s.frame_time_s : 0;
    v.clips.push_back(std::move(info));
    v.build_files.push_back(c.file);
  }
  v.engine_data = std::move(space);
  return v;
}

namespace {
// The editor must never crash on an engine failure: an exception that escapes core (for
// example std::bad_alloc on a huge build) becomes an error value with its message.
template <class R, class F>
std::function<R> guarded(F f) {
  return [f](auto&&... args) -> decltype(f(args...)) {
    try {
      return f(args...);
    } catch (const std::exception& ex) {
      return Error{std::string("internal error: ") + ex.what()};
    }
  };
}
}  // namespace

Engine make_core_engine() {
  Engine e = make_core_engine_unguarded();
  Engine g;
  g.open_space = guarded<Result<SpaceView>(const std::string&)>(e.open_space);
  g.save_space = guarded<Status(const SpaceView&, const std::string&)>(e.save_space);
  g.inspect_clip = guarded<Result<LoadedClip>(const std::string&)>(e.inspect_clip);
  g.build_space = guarded<Result<SpaceView>(const BuildRequest&, const BuildProgressFn&,
                                            const std::atomic<bool>&)>(e.build_space);
  g.synthesize =
      guarded<Result<SynthesisResult>(const SpaceView&, const std::vector<double>&, int)>(
          e.synthesize);
  g.sample_motion = guarded<Result<Motion>(const SpaceView&, int)>(e.sample_motion);
  g.write_bvh = guarded<Status(const std::string&, const Motion&)>(e.write_bvh);
  g.preprocess_clips = guarded<Result<std::vector<ClipInfo>>(
      const std::vector<std::string>&, const SpaceParameters&)>(e.preprocess_clips);
  g.solve_target =
      guarded<Result<TargetSolveOutput>(const SpaceView&, const std::string&, bool, int)>(
          e.solve_target);
  g.live_reembed = guarded<Result<SpaceView>(const SpaceView&, const SpaceParameters&,
                                             const std::atomic<bool>&)>(e.live_reembed);
  g.live_prepare = guarded<Status(const SpaceView&, const std::atomic<bool>&)>(e.live_prepare);
  return g;
}

Engine make_core_engine_unguarded() {
  Engine e;
  e.open_space = [](const std::string& path) -> Result<SpaceView> {
    Result<Space> s = load_space(path);
    if (!s) return Error{s.error()};
    return make_space_view(std::make_shared<const Space>(std::move(s.value())),
                           std::filesystem::path(path).stem().string());
  };
  e.save_space = [](const SpaceView& view, const std::string& path) -> Status {
    const Space* s = core_space(view);
    if (!s)
      return Error{
          "this space has no engine data to save (it was not built or loaded by the engine)"};
    // The view's clip files are the ones the editor resolved (a shipped demo space names
    // its clips relative to its library): save those, so the file's clips can be found
    // (the Clips tab, rebuilds) wherever it is opened from.
    auto resolved = [&](size_t i) -> const std::string* {  // the view's file, when it differs
      if (i >= view.clips.size() || view.clips[i].name != s->clips[i].name) return nullptr;
      const std::string& f = view.clips[i].file;
      return f.empty() || f == s->clips[i].file ? nullptr : &f;
    };
    bool any = false;
    for (size_t i = 0; i < s->clips.size(); ++i) any = any || resolved(i);
    if (!any) return save_space(path, *s);  // no copy of the samples when nothing changes
    Space copy = *s;
    for (size_t i = 0; i < copy.clips.size(); ++i)
      if (const std::string* f = resolved(i)) copy.clips[i].file = *f;
    return save_space(path, copy);
  };
  e.inspect_clip = [](const std::string& path) -> Result<LoadedClip> {
    Result<ClipFile> r = read_clip_file(path, {}, true);
    if (!r) return Error{r.error()};
    const Motion& m = r->motion;
    LoadedClip clip;
    clip.name = std::filesystem::path(path).stem().string();
    clip.file = path;
    clip.frames = m.frame_count;
    clip.fps = m.fps();
    clip.joints = m.joint_count();
    clip.notes = r->warnings;
    clip.notes.insert(clip.notes.end(), r->notes.begin(), r->notes.end());
    return clip;
  };
  e.build_space = [](const BuildRequest& req, const BuildProgressFn& progress,
                     const std::atomic<bool>& cancel) -> Result<SpaceView> {
    std::vector<SourceClip> clips;
    std::vector<std::string> warnings, notes;
    for (size_t i = 0; i < req.files.size(); ++i) {
      if (cancel) return Error{kCancelledError};
      if (progress) progress(0.05 * i / req.files.size(), "reading " + req.files[i]);
      auto r = read_source_clips({req.files[i]}, warnings, notes);
      if (!r) return Error{r.error()};
      clips.push_back(std::move(r->front()));
    }
    ProgressFn inner = [&progress](double f, const std::string& stage) {
      if (progress) progress(0.05 + 0.95 * f, stage);
    };
    Result<Space> s = build_space(clips, req.params, inner, &cancel);
    if (!s) return Error{s.error()};
    SpaceView view = make_space_view(std::make_shared<const Space>(std::move(s.value())), req.name);
    view.read_notes = std::move(warnings);
    view.read_notes.insert(view.read_notes.end(), notes.begin(), notes.end());
    return view;
  };
  e.synthesize = [](const SpaceView& view, const std::vector<double>& point,
                    int k) -> Result<SynthesisResult> {
    const Space* s = core_space(view);
    if (!s) return Error{"this space has no engine data (synthesis needs a built or loaded space)"};
    if (static_cast<int>(point.size()) != s->dims())
      return Error{"the point has " + std::to_string(point.size()) +
                   " coordinates; the space has " + std::to_string(s->dims()) + " dimensions"};
    SynthesisOptions options;
    options.neighbors = k;
    return synthesize(*s, Eigen::Map<const Eigen::VectorXd>(point.data(), s->dims()), options);
  };
  e.sample_motion = [](const SpaceView& view, int point) -> Result<Motion> {
    const Space* s = core_space(view);
    if (!s) return Error{"this space has no engine data"};
    if (point < 0 || point >= s->sample_count()) return Error{"no sample " + std::to_string(point)};
    return s->samples[point];
  };
  // By extension: .bvh, or .glb/.gltf for glTF (core/bvh/clip_file.h).
  e.write_bvh = [](const std::string& path, const Motion& motion) -> Status {
    return write_clip_file(path, motion);
  };
  e.solve_target = core_solve_target;
  // The slot's preparation, made once under its mutex (whichever hook comes first).
  auto prepared = [](const SpaceView& view,
                     CancelFlag cancel) -> Result<std::shared_ptr<const LiveSpace>> {
    if (!view.live || !view.engine_data)
      return Error{"this space has no engine data to re-embed (it was not built or loaded)"};
    std::lock_guard<std::mutex> lock(view.live->mutex);
    if (!view.live->prepared) {
      Result<LiveSpace> made =
          prepare_live_space(std::static_pointer_cast<const Space>(view.engine_data), cancel);
      if (!made) return Error{made.error()};
      view.live->prepared = std::make_shared<const LiveSpace>(std::move(*made));
    }
    return std::static_pointer_cast<const LiveSpace>(view.live->prepared);
  };
  e.live_prepare = [prepared](const SpaceView& view, const std::atomic<bool>& cancel) -> Status {
    auto live = prepared(view, &cancel);
    if (!live) return Error{live.error()};
    return ok_status();
  };
  e.live_reembed = [prepared](const SpaceView& view, const SpaceParameters& params,
                              const std::atomic<bool>& cancel) -> Result<SpaceView> {
    auto live = prepared(view, nullptr);  // needed now: not given up halfway
    if (!live) return Error{live.error()};
    Result<Space> s = live_reembed(**live, params, &cancel);
    if (!s) return Error{s.error()};
    SpaceView out = make_space_view(std::make_shared<const Space>(std::move(*s)), view.name);
    out.live = view.live;
    return out;
  };
  e.preprocess_clips = [](const std::vector<std::string>& files,
                          const SpaceParameters& params) -> Result<std::vector<ClipInfo>> {
    std::vector<SourceClip> clips;
    std::vector<std::string> warnings, notes;
    auto read = read_source_clips(files, warnings, notes);
    if (!read) return Error{read.error()};
    clips = std::move(*read);
    PreprocessOptions options;
    options.cycle = params.cycle;
    options.frames = params.frames;
    Result<PreparedSet> set = preprocess(clips, options);
    if (!set) return Error{set.error()};
    std::vector<ClipInfo> out;
    for (size_t i = 0; i < set->clips.size(); ++i) {
      const PreparedClip& c = set->clips[i];
      ClipInfo info;
      info.name = c.name, info.file = c.file;
      info.source_frames = clips[i].motion.frame_count;
      info.fps = clips[i].motion.fps();
      info.cycle_begin = c.cycle_begin, info.cycle_end = c.cycle_end;
      info.warp = c.warp;
      info.period_s = c.cut_cycle ? c.period_s : 0.0;
      info.reference = static_cast<int>(i) == set->reference;
      out.push_back(std::move(info));
    }
    return out;
  };
  return e;
}

}  // namespace manimo::ui
