#include "core/space/space_builder.h"

#include <Eigen/SVD>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <utility>

#include "core/base/huge_pages.h"
#include "core/base/number_text.h"
#include "core/embed/column_isomap.h"
#include "core/embed/features.h"
#include "core/embed/isomap.h"
#include "core/embed/large_isomap.h"
#include "core/embed/projected_neighbors.h"
#include "core/space/projection_terms.h"
#include "core/space/resample.h"
#include "core/space/sample_features.h"
#include "core/space/sample_root_tracks.h"
#include "core/space/space_coverage.h"
#include "core/space/space_limits.h"

namespace manimo {
namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

IsomapOptions isomap_options(const SpaceParameters& p, CancelFlag cancel) {
  IsomapOptions o;
  o.cancel = cancel;
  o.dims = p.dims;
  o.neighbors = p.neighbors;
  o.epsilon = p.epsilon;
  return o;
}

Eigen::MatrixXd sample_features(const std::vector<Motion>& samples, const FeatureBasis& basis,
                                CancelFlag cancel = nullptr) {
  std::vector<const Motion*> ptrs;
  for (const Motion& m : samples) ptrs.push_back(&m);
  return feature_matrix(ptrs, basis, cancel);
}

// The samples' distances and the projection pivots among them; nullopt once cancelled
// (features and distances stop part-way).
struct SampleDistances {
  Eigen::MatrixXd distances;
  ProjectionPivots pivots;
};
std::optional<SampleDistances> sample_distances(const std::vector<Motion>& samples, int clip_count,
                                                const FeatureBasis& basis, CancelFlag cancel) {
  const Eigen::MatrixXd features = sample_features(samples, basis, cancel);
  if (cancel_requested(cancel)) return std::nullopt;
  SampleDistances d;
  d.distances = pairwise_distances(features, cancel);
  if (cancel_requested(cancel)) return std::nullopt;
  d.pivots = choose_projection_pivots(features, d.distances, clip_count);
  return d;
}

// A re-embedding of the dense set, with what its projection terms need (exact only).
struct Reembedding {
  IsomapResult iso;
  NeighborGraph graph;
  ProjectionPivots pivots;
};

// Exact ISOMAP of the samples. Rows near a low-dimensional subspace (a large dense set)
// get their neighbour graph without the n x n feature distances (column_isomap.h); others
// (few samples, or far from any subspace) from the distance matrix.
Result<Reembedding> reembed_exact(Space& s, const FeatureBasis& basis,
                                  const IsomapOptions& options) {
  Reembedding r;
  const int clip_count = s.clip_count();
  Eigen::MatrixXd by_column = sample_feature_columns(s, basis, options.cancel);
  if (cancel_requested(options.cancel)) return Error{kCancelledError};
  if (projection_may_pay(by_column.cols(), by_column.rows())) {
    RowProjection plan = projected_neighbors_plan(std::move(by_column));
    if (plan.basis.cols() > 0) {
      r.pivots = choose_projection_pivots_of_columns(plan.by_column, clip_count);
      auto iso = isomap_of_columns(std::move(plan), options);
      if (!iso) return Error{iso.error()};
      r.iso = std::move(iso->iso);
      r.graph = std::move(iso->graph);
      return r;
    }
    by_column = std::move(plan.by_column);
  }
  // Turned once (feature_matrix's rows): a column-major row strides by n.
  Eigen::MatrixXd features(by_column.cols(), by_column.rows());
  advise_huge_pages(features.data(), sizeof(double) * features.size());
  features = by_column.transpose();
  by_column = Eigen::MatrixXd();
  const Eigen::MatrixXd distances = pairwise_distances(features, options.cancel);
  if (cancel_requested(options.cancel)) return Error{kCancelledError};
  r.pivots = choose_projection_pivots(features, distances, clip_count);
  features = Eigen::MatrixXd();
  auto iso = isomap(distances, options);
  if (!iso) return Error{iso.error()};
  r.iso = std::move(*iso);
  r.graph = r.iso.epsilon_used > 0 ? epsilon_graph(distances, r.iso.epsilon_used)
                                   : knn_graph(distances, r.iso.neighbors_used);
  return r;
}

// Landmark ISOMAP of the samples' feature rows, for dense sets too large for exact ISOMAP.
Result<Reembedding> reembed_large(Space& s, const FeatureBasis& basis,
                                  const IsomapOptions& options) {
  Eigen::MatrixXd by_column = sample_feature_columns(s, basis, options.cancel);
  if (cancel_requested(options.cancel)) return Error{kCancelledError};
  auto iso = landmark_isomap_of_columns(std::move(by_column), options, kReembedLandmarks);
  if (!iso) return Error{iso.error()};
  Reembedding r;
  r.iso = std::move(*iso);
  return r;
}

}  // namespace

Eigen::MatrixXd align_to_clips(const Eigen::MatrixXd& coords, const Eigen::MatrixXd& clip_coords) {
  const Eigen::MatrixXd& target = clip_coords;
  const int n = static_cast<int>(target.rows());
  const Eigen::RowVectorXd c_mean = coords.topRows(n).colwise().mean();
  const Eigen::RowVectorXd t_mean = target.colwise().mean();
  const Eigen::MatrixXd a = coords.topRows(n).rowwise() - c_mean;
  const Eigen::MatrixXd b = target.rowwise() - t_mean;
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(a.transpose() * b,
                                        Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Eigen::MatrixXd r = svd.matrixU() * svd.matrixV().transpose();
  return ((coords.rowwise() - c_mean) * r).rowwise() + t_mean;
}

FeatureBasis space_feature_basis(const Space& space) {
  std::vector<const Motion*> clips;
  for (int i = 0; i < space.clip_count(); ++i) clips.push_back(&space.samples[i]);
  return feature_basis(clips, joint_weights(space.skeleton, space.body_root));
}

Status validate_space_parameters(const SpaceParameters& p) {
  if (p.dims < 1 || p.dims > 10)
    return Error{"dims must be between 1 and 10 (got " + std::to_string(p.dims) + ")"};
  if (p.neighbors < 0)
    return Error{"neighbors must be positive (got " + std::to_string(p.neighbors) + ")"};
  if (!(p.epsilon >= 0.0) || !std::isfinite(p.epsilon)) return Error{"epsilon must be positive"};
  if (p.neighbors > 0 && p.epsilon > 0.0)
    return Error{"give either neighbors or epsilon, not both"};
  if (p.samples < 0 || p.samples > kMaxDenseSamples)
    return Error{"samples must be between 0 and " + std::to_string(kMaxDenseSamples) +
                 " (the dense set is re-embedded with n^2 memory) (got " +
                 std::to_string(p.samples) + ")"};
  if (!(p.lambda >= kMinLambda && p.lambda <= kMaxLambda))
    return Error{"lambda must be between 0.5 and 3 (got " + number_text(p.lambda) + ")"};
  if (!(p.time_limit_s >= 0.0) || !std::isfinite(p.time_limit_s))
    return Error{"time-limit must be a finite number of seconds, 0 or more (got " +
                 number_text(p.time_limit_s) + ")"};
  // 0: the reference clip's length.
  if (p.frames < 0 || p.frames == 1 || p.frames > kMaxSpaceFrames)
    return Error{"frames must be between 2 and " + std::to_string(kMaxSpaceFrames) + " (got " +
                 std::to_string(p.frames) + ")"};
  if (p.passes < 1 || p.passes > 100) return Error{"passes must be between 1 and 100"};
  return ok_status();
}

Result<Space> build_space(const std::vector<SourceClip>& clips, const SpaceParameters& p,
                          const ProgressFn& progress, const std::atomic<bool>* cancel,
                          BuildStats* stats_out, DenseSamples dense) {
  if (auto v = validate_space_parameters(p); !v) return Error{v.error()};
  const auto t0 = Clock::now();
  BuildStats stats;
  auto report = [&](double lo, double hi) -> ProgressFn {
    if (!progress) return {};
    return [&progress, lo, hi](double f, const std::string& stage) {
      progress(lo + (hi - lo) * f, stage);
    };
  };
  auto cancelled = [&] { return cancel && cancel->load(); };
  const bool resample = p.samples > static_cast<int>(clips.size());
  // Progress: preprocessing 0-25 %, clips' ISOMAP to 35 %, then the passes share the rest
  // (each: 40 % resampling, 60 % re-embedding).
  const double pre_end = 0.25, embed_end = 0.35;

  // 1. Preprocessing.
  PreprocessOptions po;
  po.cycle = p.cycle;
  po.frames = p.frames;
  po.cancel = cancel;
  auto prepared = preprocess(clips, po, report(0.0, pre_end));
  if (!prepared) return Error{prepared.error()};
  if (cancelled()) return Error{kCancelledError};
  PreparedSet& set = *prepared;
  stats.preprocess_s = since(t0);
  // A space its file could not hold is refused now, before the long part.
  const std::uint64_t total = std::max<std::uint64_t>(set.clips.size(), p.samples);
  if (Status fits = validate_space_size(total, set.frames, set.skeleton.joint_count()); !fits) {
    const std::uint64_t per_sample = static_cast<std::uint64_t>(set.frames) *
                                     static_cast<std::uint64_t>(set.skeleton.joint_count()) * 56;
    const std::uint64_t fit = std::min<std::uint64_t>(
        kMaxSpaceSamples, per_sample > 0 ? kMaxSpaceMotionBytes / per_sample : 0);
    return Error{"the space would be too large: " + fits.error() + " (at most " +
                 std::to_string(fit) + " samples of this length)"};
  }

  Space s;
  s.parameters = p;
  s.skeleton = set.skeleton;
  s.frame_time_s = set.frame_time_s;
  s.frames = set.frames;
  s.body_root = set.body_root;
  s.body_forward_local = set.body_forward_local;
  s.reference = set.reference;
  s.cyclic = set.cyclic;
  std::vector<std::string> names;
  for (const PreparedClip& c : set.clips) names.push_back(c.name);
  const std::vector<std::string> labels = labels_from_names(names);
  for (size_t i = 0; i < set.clips.size(); ++i) {
    PreparedClip& c = set.clips[i];
    SpaceClip sc;
    sc.name = c.name;
    sc.file = c.file;
    sc.label = labels[i];
    sc.source_frames = i < clips.size() ? clips[i].motion.frame_count : 0;
    sc.cycle_begin = c.cycle_begin;
    sc.cycle_end = c.cycle_end;
    sc.warp = c.warp;
    s.clips.push_back(std::move(sc));
    s.samples.push_back(std::move(c.motion));
  }
  for (const std::string& n : set.notes) s.notes.push_back(n);
  if (Status kept = prepare_effector(s); !kept) return Error{kept.error()};
  // Exports follow the sources' convention; a mixed set follows its first clip.
  if (!clips.empty()) {
    s.source_convention = clips[0].convention;
    for (const SourceClip& c : clips)
      if (c.convention != s.source_convention) {
        s.notes.push_back("the clips use different axes or units (" + c.name + ": " +
                          convention_name(c.convention) + "); exports use the first clip's (" +
                          convention_name(s.source_convention) + ")");
        break;
      }
  }

  // 2. Features and ISOMAP of the clips.
  const auto t_embed = Clock::now();
  if (progress) progress(pre_end, "ISOMAP of the clips");
  const FeatureBasis basis = space_feature_basis(s);
  std::optional<SampleDistances> clip_distances =
      sample_distances(s.samples, s.clip_count(), basis, cancel);
  if (!clip_distances) return Error{kCancelledError};
  auto clip_space = isomap(clip_distances->distances, isomap_options(p, cancel));
  if (!clip_space) return Error{clip_space.error()};
  for (const std::string& n : clip_space->notes) s.notes.push_back(n);
  s.clip_coords = clip_space->coords;
  s.clip_residual_variance = clip_space->residual_variance;
  s.coords = s.clip_coords;
  s.resample_coords = s.clip_coords;
  s.residual_variance = clip_space->residual_variance;
  s.neighbors_used = clip_space->neighbors_used;
  if (!resample)
    s.projection = make_projection_terms(*clip_space, clip_distances->distances, s.coords,
                                         std::move(clip_distances->pivots));
  clip_distances.reset();
  stats.embed_s = since(t_embed);
  if (cancelled()) return Error{kCancelledError};

  // 3. Dense resampling, pass by pass; the set is re-embedded after each pass.
  if (resample) {
    const int n0 = s.clip_count();
    Eigen::MatrixXd current = s.clip_coords;
    Eigen::MatrixXd made = s.clip_coords;  // each sample's point when it was made
    const bool on_demand = dense == DenseSamples::OnDemand;
    for (int pass = 1; pass <= p.passes; ++pass) {
      const auto t_res = Clock::now();
      ResampleOptions ro;
      ro.target_samples =
          n0 + static_cast<int>(static_cast<long>(p.samples - n0) * pass / p.passes);
      ro.lambda = p.lambda;
      ro.time_limit_s = std::max(0.0, p.time_limit_s - stats.resample_s);
      ro.seed = p.seed + static_cast<std::uint64_t>(pass - 1);
      ro.effector = s.effector;
      const double span = (1.0 - embed_end) / p.passes;
      const double lo = embed_end + span * (pass - 1);
      const int before = static_cast<int>(current.rows());
      // On demand: the points and recipes only; the motions are never made.
      std::vector<Motion> no_motions;
      auto rs = dense_resample(current, on_demand ? no_motions : s.samples, s.recipes, s.body(), ro,
                               report(lo, lo + span * 0.4), cancel);
      if (!rs) return Error{rs.error()};
      if (rs->cancelled) return Error{kCancelledError};
      stats.resample_s += since(t_res);
      stats.candidates += rs->candidates;
      stats.threshold = rs->threshold;
      stats.initial_threshold = rs->initial_threshold;
      stats.shrinks += rs->shrinks;
      stats.hit_time_limit = stats.hit_time_limit || rs->hit_time_limit;
      stats.stalled = stats.stalled || rs->stalled;
      if (on_demand) {
        if (s.pending.empty()) s.pending.assign(s.samples.size(), false);
        s.samples.resize(static_cast<size_t>(current.rows()));
        s.pending.resize(static_cast<size_t>(current.rows()), true);
      }
      made.conservativeResize(current.rows(), current.cols());
      made.bottomRows(current.rows() - before) = current.bottomRows(current.rows() - before);
      if (rs->hit_time_limit)
        s.notes.push_back("resampling pass " + std::to_string(pass) +
                          " stopped at the time limit with " + std::to_string(current.rows()) +
                          " samples");
      if (rs->stalled)
        s.notes.push_back("resampling pass " + std::to_string(pass) +
                          " found no room for more samples at lambda " + number_text(p.lambda) +
                          " and stopped with " + std::to_string(current.rows()) + " samples");

      // 4. Re-embed the dense set.
      const auto t_re = Clock::now();
      if (progress) progress(lo + span * 0.4, "ISOMAP of the dense samples");
      // Exact ISOMAP up to kMaxExactReembedSamples; above, its n x n matrices (16 n^2 bytes)
      // would dominate memory, so landmark ISOMAP of the feature rows bounds it
      // (core/embed/large_isomap.h). Such a space has no all-pairs geodesics to make
      // projection terms of.
      const bool exact = s.sample_count() <= kMaxExactReembedSamples;
      auto embedded = exact ? reembed_exact(s, basis, isomap_options(p, cancel))
                            : reembed_large(s, basis, isomap_options(p, cancel));
      if (!embedded) return Error{embedded.error()};
      if (cancelled()) return Error{kCancelledError};
      for (const std::string& n : embedded->iso.notes) s.notes.push_back("dense set: " + n);
      current = align_to_clips(embedded->iso.coords, s.clip_coords);
      s.projection = exact ? make_projection_terms(embedded->iso, std::move(embedded->graph),
                                                   current, std::move(embedded->pivots))
                           : ProjectionTerms{};
      s.residual_variance = embedded->iso.residual_variance;
      s.neighbors_used = embedded->iso.neighbors_used;
      stats.reembed_s += since(t_re);
      if (rs->stalled || rs->hit_time_limit) break;
    }
    s.coords = current;
    s.resample_coords = made;
  }
  s.max_spacing = max_nearest_spacing(s.coords);
  if (resample) fill_hull_holes(s);  // re-embedding leaves parts of the hull without samples
  update_effector_tracks(s);
  update_root_tracks(s);
  if (progress) progress(1.0, "done");
  stats.seconds = since(t0);
  if (stats_out) *stats_out = stats;
  if (Status valid = validate_space(s); !valid)
    return Error{"internal error: the built space is invalid: " + valid.error()};
  return s;
}

}  // namespace manimo
