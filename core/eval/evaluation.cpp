#include "core/eval/evaluation.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/control/projection_refine.h"
#include "core/prep/common_frame.h"
#include "core/space/space_builder.h"
#include "core/space/space_projection.h"
#include "core/space/synthesis.h"

namespace manimo {

namespace {

// What a source clip's raw cycle (the frames preprocessing kept) measures.
struct RawValues {
  double speed = 0, cadence = 0, jitter = 0, world_jitter = 0, foot_skating = 0, seam = 0;
};

RawValues raw_values(const Motion& raw, const SpaceClip& sc, const BodyRoot& body, bool cyclic,
                     int foot) {
  RawValues v;
  const bool cut = cyclic && sc.cycle_end < raw.frame_count;
  const int first = cut ? sc.cycle_begin : 0;
  const int last = cut ? sc.cycle_end : raw.frame_count - 1;  // a cut cycle's closing frame
  const double period_frames = cut ? last - first : std::max(1, last - first);
  v.speed = root_speed(raw, body, first, last);
  v.cadence = 1.0 / (period_frames * raw.frame_time_s);
  v.jitter = mean_joint_acceleration(body_frame_positions(raw, body, first, last + 1),
                                     raw.frame_time_s, false);
  v.world_jitter = mean_world_joint_acceleration(raw, body, first, last + 1, false);
  v.foot_skating = foot_skating_speed(raw, foot, first, last + 1);
  if (cut) v.seam = loop_seam_ratio(body_frame_positions(raw, body, first, last));
  return v;
}

// The same measures of a space motion (L frames; one loop when the space is cyclic).
RawValues motion_values(const Motion& m, const BodyRoot& body, bool cyclic, int foot) {
  RawValues v;
  const int n = m.frame_count;
  v.speed = root_speed(m, body, 0, n - 1);
  v.cadence = 1.0 / ((cyclic ? n : std::max(1, n - 1)) * m.frame_time_s);
  const BodyFramePositions p = body_frame_positions(m, body);
  v.jitter = mean_joint_acceleration(p, m.frame_time_s, cyclic);
  v.world_jitter = mean_world_joint_acceleration(m, body, 0, n, cyclic);
  v.foot_skating = foot_skating_speed(m, foot, 0, n);
  if (cyclic) v.seam = loop_seam_ratio(p);
  return v;
}

double ratio(double a, double b) { return b > 0 ? a / b : 0.0; }

int nearest_row(const Eigen::MatrixXd& coords, int rows, const Eigen::VectorXd& p) {
  int best = 0;
  double best_d = std::numeric_limits<double>::infinity();
  for (int i = 0; i < rows; ++i) {
    const double d = (coords.row(i).transpose() - p).squaredNorm();
    if (d < best_d) best_d = d, best = i;
  }
  return best;
}

// A space, what projecting into it needs, and its source clips' raw values.
struct EvalSpace {
  Space space;
  SpaceProjector projector;
  std::vector<RawValues> raw;
};

Result<EvalSpace> make_eval_space(const std::vector<SourceClip>& clips,
                                  const SpaceParameters& parameters, int foot) {
  auto space = build_space(clips, parameters);
  if (!space) return Error{space.error()};
  auto projector = make_space_projector(*space);
  if (!projector) return Error{projector.error()};
  EvalSpace e{std::move(*space), std::move(*projector), {}};
  for (int c = 0; c < e.space.clip_count(); ++c)
    e.raw.push_back(
        raw_values(clips[c].motion, e.space.clips[c], e.space.body(), e.space.cyclic, foot));
  return e;
}

Result<HeldOutResult> evaluate_held_out(const EvalSpace& full, const EvalSpace& bare,
                                        const SourceClip& clip, const std::string& label,
                                        const std::vector<std::string>& clip_labels,
                                        const EvalOptions& options, int foot) {
  const Space& s = full.space;
  const BodyRoot body = s.body();
  HeldOutResult r;
  r.name = clip.name;
  r.label = label;
  auto projected = project_clip(s, full.projector, clip);
  if (!projected) return Error{clip.name + ": " + projected.error()};
  SynthesisOptions so;
  so.neighbors = options.synthesis_neighbors;
  so.clip_blend = options.clip_blend;
  auto placed = [&](const EvalSpace& e, const ClipProjection& p) -> Result<Eigen::VectorXd> {
    if (!options.refine_projection) return p.coordinates;
    auto refined = refine_projected_point(e.space, e.projector.basis, p.feature, p.coordinates, so);
    if (!refined) return Error{refined.error()};
    return refined->coordinates;
  };
  r.isomap_point = projected->coordinates;
  auto point = placed(full, *projected);
  if (!point) return Error{clip.name + ": " + point.error()};
  r.point = *point;
  auto synth = synthesize(s, r.point, so);
  if (!synth) return Error{clip.name + ": " + synth.error()};
  r.outside = synth->outside_data;

  const BodyFramePositions target = body_frame_positions(clip.motion, body);
  auto error_of = [&](const Motion& m) {
    return subsequence_joint_error(body_frame_positions(m, body), target, s.cyclic).error;
  };
  r.synthesis_error = error_of(synth->motion);
  const int nearest_clip = nearest_row(s.coords, s.clip_count(), r.point);
  r.nearest_clip = s.clips[nearest_clip].name;
  r.nearest_style_matches = !label.empty() && clip_labels[nearest_clip] == label;
  r.nearest_clip_error = error_of(s.samples[nearest_clip]);
  r.nearest_sample_error = error_of(s.samples[nearest_row(s.coords, s.sample_count(), r.point)]);

  auto bare_point = project_clip(bare.space, bare.projector, clip);
  if (!bare_point) return Error{clip.name + ": " + bare_point.error()};
  auto bare_placed = placed(bare, *bare_point);
  if (!bare_placed) return Error{clip.name + ": " + bare_placed.error()};
  auto bare_synth = synthesize(bare.space, *bare_placed, so);
  if (!bare_synth) return Error{clip.name + ": " + bare_synth.error()};
  r.no_resampling_error = error_of(bare_synth->motion);

  // The synthesised motion against the blend of its sources' raw values.
  std::vector<double> w(s.clip_count(), 0.0);
  if (!synth->clips.empty()) {
    for (const ClipWeight& c : synth->clips) w[c.clip] = c.weight;
  } else {
    for (size_t i = 0; i < synth->neighbors.size(); ++i) {
      const std::vector<double> cw = clip_weights_of_sample(s, synth->neighbors[i]);
      for (int c = 0; c < s.clip_count(); ++c) w[c] += synth->weights[i] * cw[c];
    }
  }
  RawValues blend;
  for (int c = 0; c < s.clip_count(); ++c) {
    blend.speed += w[c] * full.raw[c].speed;
    blend.cadence += w[c] * full.raw[c].cadence;
    blend.jitter += w[c] * full.raw[c].jitter;
    blend.world_jitter += w[c] * full.raw[c].world_jitter;
  }
  const RawValues mine = motion_values(synth->motion, body, s.cyclic, foot);
  r.jitter_ratio = ratio(mine.jitter, blend.jitter);
  r.world_jitter_ratio = ratio(mine.world_jitter, blend.world_jitter);
  r.speed_ratio = ratio(mine.speed, blend.speed);
  r.cadence_ratio = ratio(mine.cadence, blend.cadence);
  r.foot_skating = mine.foot_skating;
  r.seam_ratio = mine.seam;
  return r;
}

double mean_of(const std::vector<HeldOutResult>& v, double HeldOutResult::*field) {
  double s = 0;
  for (const HeldOutResult& r : v) s += r.*field;
  return v.empty() ? 0.0 : s / v.size();
}

}  // namespace

EvalTotals eval_totals(const EvalReport& report) {
  EvalTotals t;
  const auto& h = report.held_out;
  t.synthesis_error = mean_of(h, &HeldOutResult::synthesis_error);
  t.nearest_clip_error = mean_of(h, &HeldOutResult::nearest_clip_error);
  t.nearest_sample_error = mean_of(h, &HeldOutResult::nearest_sample_error);
  t.no_resampling_error = mean_of(h, &HeldOutResult::no_resampling_error);
  t.jitter_ratio = mean_of(h, &HeldOutResult::jitter_ratio);
  t.world_jitter_ratio = mean_of(h, &HeldOutResult::world_jitter_ratio);
  int wins = 0, style = 0;
  for (const HeldOutResult& r : h) {
    wins += r.synthesis_error < r.nearest_clip_error ? 1 : 0;
    style += r.nearest_style_matches ? 1 : 0;
    t.speed_ratio_worst = std::max(t.speed_ratio_worst, std::abs(r.speed_ratio - 1));
    t.cadence_ratio_worst = std::max(t.cadence_ratio_worst, std::abs(r.cadence_ratio - 1));
  }
  if (!h.empty())
    t.synthesis_wins = double(wins) / h.size(), t.style_1nn = double(style) / h.size();
  t.rate_min = std::numeric_limits<double>::infinity();
  t.rate_max = 0;
  for (const PreparedResult& p : report.prepared) {
    t.prepared_jitter_ratio += p.jitter_ratio / report.prepared.size();
    t.prepared_world_jitter_ratio += p.world_jitter_ratio / report.prepared.size();
    t.frozen += p.rate.frozen;
    t.skipped += p.rate.skipped;
    t.rate_min = std::min(t.rate_min, p.rate.min_ratio);
    t.rate_max = std::max(t.rate_max, p.rate.max_ratio);
  }
  if (report.prepared.empty()) t.rate_min = 0;
  return t;
}

Result<EvalReport> evaluate(const std::vector<SourceClip>& clips,
                            const std::vector<SourceClip>& holdout, const EvalOptions& options,
                            const ProgressFn& progress, const std::atomic<bool>* cancel) {
  if (holdout.empty() && !options.leave_one_out)
    return Error{"nothing to evaluate: give held-out clips (--holdout) or --leave-one-out"};
  if (options.synthesis_neighbors < 1) return Error{"the neighbour count must be at least 1"};
  if (options.clip_blend < 0) return Error{"the clip blend count must be at least 0"};
  auto cancelled = [&] { return cancel && cancel->load(); };
  SpaceParameters bare_parameters = options.parameters;
  bare_parameters.samples = 0;

  std::vector<const Motion*> motions;
  for (const SourceClip& c : clips) motions.push_back(&c.motion);
  const int foot = analyse_body(motions).left_foot;

  std::vector<std::string> names;
  for (const SourceClip& c : clips) names.push_back(c.name);
  for (const SourceClip& c : holdout) names.push_back(c.name);
  const std::vector<std::string> labels = labels_from_names(names);

  const int steps = 1 + static_cast<int>(holdout.size()) +
                    (options.leave_one_out ? static_cast<int>(clips.size()) : 0);
  int done = 0;
  auto report_step = [&](const std::string& stage) {
    if (progress) progress(double(done) / steps, stage);
  };

  report_step("building the space of all clips");
  auto full = make_eval_space(clips, options.parameters, foot);
  if (!full) return Error{full.error()};
  const Space& s = full->space;
  EvalReport report;
  report.clip_count = s.clip_count();
  report.sample_count = s.sample_count();
  report.frames = s.frames;
  report.cyclic = s.cyclic;
  report.notes = s.notes;
  report.residual_variance = s.dims() <= static_cast<int>(s.residual_variance.size())
                                 ? s.residual_variance[s.dims() - 1]
                                 : 0.0;
  for (int c = 0; c < s.clip_count(); ++c) {
    const SpaceClip& sc = s.clips[c];
    PreparedResult p;
    p.name = sc.name;
    const bool cut = s.cyclic && sc.cycle_end < clips[c].motion.frame_count;
    p.rate = warp_rate(sc.warp, cut ? sc.cycle_end : -1.0);
    const RawValues mine = motion_values(s.samples[c], s.body(), s.cyclic, foot);
    const RawValues& raw = full->raw[c];
    p.jitter_ratio = ratio(mine.jitter, raw.jitter);
    p.world_jitter_ratio = ratio(mine.world_jitter, raw.world_jitter);
    p.speed_ratio = ratio(mine.speed, raw.speed);
    p.cadence_ratio = ratio(mine.cadence, raw.cadence);
    p.foot_skating = mine.foot_skating;
    p.raw_foot_skating = raw.foot_skating;
    p.seam_ratio = mine.seam;
    p.raw_seam_ratio = raw.seam;
    report.prepared.push_back(p);
    if (!labels[c].empty()) {
      ++report.labelled_clips;
      int best = -1;
      double best_d = std::numeric_limits<double>::infinity();
      for (int o = 0; o < s.clip_count(); ++o) {
        const double d = (s.coords.row(o) - s.coords.row(c)).squaredNorm();
        if (o != c && d < best_d) best_d = d, best = o;
      }
      if (best >= 0 && labels[best] == labels[c]) ++report.style_matches;
    }
  }
  report.coverage = space_coverage(s, options.coverage_grid);
  ++done;

  std::vector<std::string> clip_labels(labels.begin(), labels.begin() + clips.size());
  if (!holdout.empty()) {
    auto bare = make_eval_space(clips, bare_parameters, foot);
    if (!bare) return Error{bare.error()};
    for (size_t h = 0; h < holdout.size(); ++h) {
      if (cancelled()) return Error{"evaluation cancelled"};
      report_step("evaluating " + holdout[h].name);
      auto r = evaluate_held_out(*full, *bare, holdout[h], labels[clips.size() + h], clip_labels,
                                 options, foot);
      if (!r) return Error{r.error()};
      report.held_out.push_back(std::move(*r));
      ++done;
    }
  }
  if (options.leave_one_out) {
    for (size_t i = 0; i < clips.size(); ++i) {
      if (cancelled()) return Error{"evaluation cancelled"};
      report_step("leaving out " + clips[i].name);
      std::vector<SourceClip> others;
      std::vector<std::string> other_labels;
      for (size_t c = 0; c < clips.size(); ++c)
        if (c != i) others.push_back(clips[c]), other_labels.push_back(clip_labels[c]);
      auto space = make_eval_space(others, options.parameters, foot);
      if (!space) return Error{"without " + clips[i].name + ": " + space.error()};
      auto bare = make_eval_space(others, bare_parameters, foot);
      if (!bare) return Error{"without " + clips[i].name + ": " + bare.error()};
      auto r =
          evaluate_held_out(*space, *bare, clips[i], clip_labels[i], other_labels, options, foot);
      if (!r) return Error{r.error()};
      report.held_out.push_back(std::move(*r));
      ++done;
    }
  }
  if (progress) progress(1.0, "done");
  return report;
}

}  // namespace manimo
