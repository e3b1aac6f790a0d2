#include "core/space/live_reembed.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

#include "core/base/number_text.h"
#include "core/base/parallel_for.h"
#include "core/embed/features.h"
#include "core/embed/isomap.h"
#include "core/motion/motion_blend.h"
#include "core/space/effector_blend.h"
#include "core/space/resample.h"
#include "core/space/sample_root_tracks.h"
#include "core/space/space_builder.h"
#include "core/space/space_coverage.h"
#include "core/space/space_limits.h"

namespace manimo {
namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

// Rows and columns `keep` of a square matrix.
Eigen::MatrixXd gather(const Eigen::MatrixXd& m, const std::vector<int>& keep) {
  const Eigen::Index n = static_cast<Eigen::Index>(keep.size());
  Eigen::MatrixXd out(n, n);
  for (Eigen::Index j = 0; j < n; ++j)
    for (Eigen::Index i = 0; i < n; ++i) out(i, j) = m(keep[i], keep[j]);
  return out;
}

// The notes build_space writes before its first ISOMAP (preprocessing, conventions): the base's
// leading notes up to the first one a later stage wrote.
std::vector<std::string> preprocessing_notes(const Space& s) {
  static const char* const later[] = {"k = ",       "graph had",       "eigenvalue",
                                      "dense set:", "resampling pass", "live re-embedding"};
  std::vector<std::string> out;
  for (const std::string& n : s.notes) {
    for (const char* prefix : later)
      if (n.rfind(prefix, 0) == 0) return out;
    out.push_back(n);
  }
  return out;
}

std::string k_text(const SpaceParameters& p) {
  if (p.epsilon > 0) return "epsilon " + number_text(p.epsilon);
  return p.neighbors > 0 ? "k " + std::to_string(p.neighbors) : "automatic k";
}

}  // namespace

Result<LiveSpace> prepare_live_space(std::shared_ptr<const Space> base, CancelFlag cancel) {
  const auto t0 = Clock::now();
  if (!base) return Error{"live re-embedding needs a space"};
  const Space& s = *base;
  for (int i = 0; i < s.sample_count(); ++i)
    if (!s.sample_ready(i)) return Error{"live re-embedding needs every sample replayed"};
  const int n0 = s.clip_count(), embedded = s.embedded_count();
  if (embedded > kMaxExactReembedSamples)
    return Error{"live re-embedding works on spaces of at most " +
                 std::to_string(kMaxExactReembedSamples) + " embedded samples (this one has " +
                 std::to_string(embedded) + "): use a full build"};
  if (n0 < 3 || embedded < n0 || s.clip_coords.rows() != n0 ||
      s.resample_coords.rows() != s.sample_count())
    return Error{"live re-embedding: the space's clips and coordinates do not match"};
  LiveSpace live;
  live.base = base;
  live.embedded = embedded;
  const SpaceParameters& p = s.parameters;
  const int d = static_cast<int>(s.clip_coords.cols());
  if (embedded == n0)
    live.why_not_filter =
        "this space has no dense samples to re-filter: change lambda or N with "
        "a full build";
  else if (p.passes != 1)
    live.why_not_filter = "lambda and N are re-filtered only in a one-pass space (this one has " +
                          std::to_string(p.passes) + " passes): change them with a full build";
  live.can_filter = live.why_not_filter.empty();
  live.volume = reachable_volume(s.clip_coords);
  if (live.can_filter && !(live.volume > 0))
    live.can_filter = false, live.why_not_filter = "the clips span no region to resample";
  live.made = s.resample_coords.topRows(embedded);
  if (live.can_filter) {
    live.built_threshold =
        p.lambda * uniform_nearest_spacing(live.volume, std::max(p.samples, n0), d);
    // The extra samples: resampling goes on from the built set, blending the clips only.
    ResampleOptions o;
    o.target_samples = live_pool_target(n0, p.samples);
    o.lambda = p.lambda;
    o.seed = p.seed + 1;
    o.time_limit_s = std::max(1.0, p.time_limit_s);
    o.start_samples = n0;
    std::vector<Motion> no_motions;
    auto extended =
        dense_resample(live.made, no_motions, live.extra_recipes, s.body(), o, {}, cancel);
    if (!extended) return Error{"live re-embedding: " + extended.error()};
    if (extended->cancelled) return Error{kCancelledError};
    live.extra.resize(live.extra_recipes.size());
    parallel_for(static_cast<int>(live.extra.size()), [&](int i) {
      const SampleRecipe& r = live.extra_recipes[i];
      blend_space_samples(s, r.sources, r.weights, live.extra[i]);
    });
  }
  std::vector<const Motion*> motions;
  for (int i = 0; i < embedded; ++i) motions.push_back(&s.samples[i]);
  for (const Motion& m : live.extra) motions.push_back(&m);
  const Eigen::MatrixXd features = feature_matrix(motions, space_feature_basis(s), cancel);
  if (cancel_requested(cancel)) return Error{kCancelledError};
  live.distances = pairwise_distances(features, cancel);
  if (cancel_requested(cancel)) return Error{kCancelledError};
  live.pivots = choose_projection_pivots(features, live.distances, n0);
  // r_i: each dense sample's spacing when made, relative to the built tau.
  for (int i = n0; i < live.pool(); ++i) {
    double nearest2 = std::numeric_limits<double>::infinity();
    for (int j = 0; j < i; ++j)
      nearest2 = std::min(nearest2, (live.made.row(i) - live.made.row(j)).squaredNorm());
    const double r = live.built_threshold > 0 ? std::sqrt(nearest2) / live.built_threshold : 1.0;
    // A hair below, so the space's own tau keeps exactly its samples despite rounding.
    live.spacing_scale.push_back(std::min(1.0, r) * (1.0 - 1e-9));
  }
  live.prepare_s = since(t0);
  return live;
}

int live_pool_target(int clips, int samples) {
  const long target = clips + static_cast<long>(kLivePoolFactor) * std::max(0, samples - clips);
  return static_cast<int>(std::min<long>(target, kMaxExactReembedSamples));
}

std::vector<int> live_dense_selection(const LiveSpace& live, double lambda, int samples,
                                      double* threshold) {
  const Space& s = *live.base;
  const int n0 = s.clip_count();
  std::vector<int> kept;
  if (threshold) *threshold = 0;
  if (!live.can_filter) {
    for (int i = n0; i < live.pool(); ++i) kept.push_back(i);
    return kept;
  }
  const int target = std::max(samples, n0);
  const int want = target - n0;
  if (want <= 0) return kept;
  const int d = static_cast<int>(s.clip_coords.cols());
  const double tau = lambda * uniform_nearest_spacing(live.volume, target, d);
  std::vector<int> points;  // the clips and the samples kept so far
  for (int i = 0; i < n0; ++i) points.push_back(i);
  std::vector<bool> taken(static_cast<size_t>(live.pool()), false);
  // When the made samples run out before N, tau shrinks by 10 % and the rest are filtered
  // again, as resampling shrinks it when candidates run out (resample.h).
  double scale = 1.0;
  for (int shrink = 0; shrink <= kLiveMaxShrinks && static_cast<int>(kept.size()) < want;
       ++shrink, scale *= 0.9) {
    for (int i = n0; i < live.pool() && static_cast<int>(kept.size()) < want; ++i) {
      if (taken[i]) continue;
      const double t = scale * tau * live.spacing_scale[i - n0], t2 = t * t;
      bool far_enough = true;
      for (int j : points)
        if ((live.made.row(i) - live.made.row(j)).squaredNorm() < t2) {
          far_enough = false;
          break;
        }
      if (!far_enough) continue;
      points.push_back(i);
      kept.push_back(i);
      taken[i] = true;
    }
    if (threshold) *threshold = scale * tau;
  }
  std::sort(kept.begin(), kept.end());
  return kept;
}

Result<Space> live_reembed(const LiveSpace& live, const SpaceParameters& params, CancelFlag cancel,
                           LiveStats* stats_out) {
  const auto t0 = Clock::now();
  if (!live.base) return Error{"live re-embedding needs a prepared space"};
  if (Status v = validate_space_parameters(params); !v) return Error{v.error()};
  const Space& b = *live.base;
  const SpaceParameters& bp = b.parameters;
  auto fixed = [&](const char* what, double had, double asked) -> Status {
    if (had == asked) return ok_status();
    return Error{std::string(what) + " changes only with a full build (the space has " +
                 number_text(had) + ", asked " + number_text(asked) + ")"};
  };
  for (Status st : {fixed("dims", bp.dims, params.dims), fixed("frames", bp.frames, params.frames),
                    fixed("passes", bp.passes, params.passes),
                    fixed("seed", static_cast<double>(bp.seed), static_cast<double>(params.seed)),
                    fixed("cycle", bp.cycle == CycleMode::Auto, params.cycle == CycleMode::Auto)})
    if (!st) return Error{st.error()};
  const bool refilter = params.lambda != bp.lambda || params.samples != bp.samples;
  if (refilter && !live.can_filter) return Error{live.why_not_filter};

  LiveStats stats;
  const int n0 = b.clip_count();
  // The space's own lambda and N keep the build's samples, even where it made fewer than N.
  std::vector<int> dense;
  if (refilter) {
    dense = live_dense_selection(live, params.lambda, params.samples, &stats.threshold);
  } else {
    for (int i = n0; i < live.embedded; ++i) dense.push_back(i);
    stats.threshold = live.built_threshold;
  }
  stats.kept = static_cast<int>(dense.size());
  stats.available = live.pool() - n0;
  stats.select_s = since(t0);
  if (cancel_requested(cancel)) return Error{kCancelledError};

  const auto t_iso = Clock::now();
  IsomapOptions o;
  o.dims = params.dims;
  o.neighbors = params.neighbors;
  o.epsilon = params.epsilon;
  o.cancel = cancel;
  o.raise_k_until_connected = params.neighbors == 0 && params.epsilon == 0;
  const Eigen::MatrixXd clip_distances = live.distances.topLeftCorner(n0, n0);
  auto clip_space = isomap(clip_distances, o);
  if (!clip_space) return Error{"clips: " + clip_space.error()};

  Space s;
  s.parameters = params;
  s.parameters.time_limit_s = bp.time_limit_s;
  s.parameters.keep_effector = bp.keep_effector;  // a property of the samples the build made
  s.effector = b.effector;
  s.skeleton = b.skeleton;
  s.frame_time_s = b.frame_time_s;
  s.frames = b.frames;
  s.body_root = b.body_root;
  s.body_forward_local = b.body_forward_local;
  s.reference = b.reference;
  s.cyclic = b.cyclic;
  s.clips = b.clips;
  s.source_convention = b.source_convention;
  s.notes = preprocessing_notes(b);
  for (const std::string& n : clip_space->notes) s.notes.push_back(n);
  s.clip_coords = clip_space->coords;
  s.clip_residual_variance = clip_space->residual_variance;
  s.samples.assign(b.samples.begin(), b.samples.begin() + n0);
  // The base's root tracks go with its samples (update_root_tracks makes the others at the end).
  auto track_of = [&](int i) {
    return static_cast<size_t>(i) < b.root_tracks.size() ? b.root_tracks[i] : RootMotion{};
  };
  for (int i = 0; i < n0; ++i) s.root_tracks.push_back(track_of(i));

  // As build_space: resampling happens when N exceeds the clip count.
  const bool resampled = params.samples > n0 && live.pool() > n0;
  auto pivots_of = [&](const std::vector<int>& rows) {
    ProjectionPivots p;
    p.pivots = live.pivots.pivots;
    p.distances.resize(live.pivots.distances.rows(), static_cast<Eigen::Index>(rows.size()));
    for (size_t c = 0; c < rows.size(); ++c)
      p.distances.col(static_cast<Eigen::Index>(c)) = live.pivots.distances.col(rows[c]);
    return p;
  };
  std::vector<int> rows;
  for (int i = 0; i < n0; ++i) rows.push_back(i);
  if (!resampled) {
    s.coords = s.clip_coords;
    s.resample_coords = s.clip_coords;
    s.residual_variance = clip_space->residual_variance;
    s.neighbors_used = clip_space->neighbors_used;
    s.projection = make_projection_terms(*clip_space, clip_distances, s.coords, pivots_of(rows));
    stats.isomap_s = since(t_iso);
  } else {
    rows.insert(rows.end(), dense.begin(), dense.end());
    if (!refilter)
      for (const std::string& n : b.notes)
        if (n.rfind("resampling pass", 0) == 0) s.notes.push_back(n);
    // One pass (and the extra samples): every recipe's sources are clips, all kept.
    for (int i : dense) {
      const bool built = i < live.embedded;
      s.samples.push_back(built ? b.samples[i] : live.extra[i - live.embedded]);
      s.root_tracks.push_back(built ? track_of(i) : RootMotion{});
      s.recipes.push_back(built ? b.recipes[i - n0] : live.extra_recipes[i - live.embedded]);
    }
    s.resample_coords.resize(static_cast<Eigen::Index>(rows.size()), live.made.cols());
    for (size_t r = 0; r < rows.size(); ++r)
      s.resample_coords.row(static_cast<Eigen::Index>(r)) = live.made.row(rows[r]);
    const Eigen::MatrixXd distances = gather(live.distances, rows);
    if (cancel_requested(cancel)) return Error{kCancelledError};
    auto embedded = isomap(distances, o);
    if (!embedded) return Error{"dense set: " + embedded.error()};
    for (const std::string& n : embedded->notes) s.notes.push_back("dense set: " + n);
    s.coords = align_to_clips(embedded->coords, s.clip_coords);
    s.projection = make_projection_terms(*embedded, distances, s.coords, pivots_of(rows));
    s.residual_variance = embedded->residual_variance;
    s.neighbors_used = embedded->neighbors_used;
    stats.isomap_s = since(t_iso);
  }
  if (cancel_requested(cancel)) return Error{kCancelledError};
  s.max_spacing = max_nearest_spacing(s.coords);
  const auto t_cover = Clock::now();
  if (resampled) fill_hull_holes(s);
  update_effector_tracks(s);
  stats.coverage_s = since(t_cover);
  update_root_tracks(s);
  const bool same = !refilter && params.neighbors == bp.neighbors && params.epsilon == bp.epsilon;
  if (!same) {
    std::string note = "live re-embedding of the samples a build made at " + k_text(bp) +
                       ", lambda " + number_text(bp.lambda) + ", N " + std::to_string(bp.samples);
    if (resampled)
      note += ": kept " + std::to_string(stats.kept) + " of " + std::to_string(stats.available) +
              " (" + std::to_string(live.embedded - n0) + " built, " +
              std::to_string(live.extra.size()) + " extra)";
    if (resampled && refilter && n0 + stats.kept < params.samples)
      note += " (" + std::to_string(params.samples - n0) + " asked: no more were made)";
    note += "; a full build with these parameters makes new samples";
    s.notes.push_back(note);
  }
  stats.seconds = since(t0);
  if (stats_out) *stats_out = stats;
  if (Status valid = validate_space(s); !valid)
    return Error{"internal error: the re-embedded space is invalid: " + valid.error()};
  return s;
}

}  // namespace manimo
