#include "core/space/space_projection.h"

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <optional>

#include "core/embed/features.h"
#include "core/embed/geodesic.h"
#include "core/embed/isomap.h"
#include "core/motion/pose_distance.h"
#include "core/prep/body_root.h"
#include "core/prep/common_frame.h"
#include "core/prep/cycle.h"
#include "core/prep/time_warp.h"
#include "core/prep/warp_fit.h"
#include "core/space/sample_replay.h"
#include "core/space/space_builder.h"
#include "core/space/space_limits.h"

namespace manimo {

void procrustes_fit(const Eigen::MatrixXd& from, const Eigen::MatrixXd& to,
                    Eigen::RowVectorXd& from_mean, Eigen::RowVectorXd& to_mean,
                    Eigen::MatrixXd& rotation) {
  from_mean = from.colwise().mean();
  to_mean = to.colwise().mean();
  const Eigen::MatrixXd a = from.rowwise() - from_mean;
  const Eigen::MatrixXd b = to.rowwise() - to_mean;
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(a.transpose() * b,
                                        Eigen::ComputeFullU | Eigen::ComputeFullV);
  rotation = svd.matrixU() * svd.matrixV().transpose();
}

Result<Motion> prepare_clip_for_space(const Space& s, const SourceClip& clip) {
  const std::string who = clip.file.empty() ? clip.name : clip.file;
  const std::string diff = skeleton_difference(s.skeleton, clip.motion.skeleton());
  if (!diff.empty()) return Error{who + ": its skeleton differs from the space's: " + diff};
  const int n = clip.motion.frame_count;
  if (n < 2)
    return Error{who + ": a clip needs at least 2 frames (it has " + std::to_string(n) + ")"};

  SourceClip folded;  // a clip that moves a joint above the space's body root (body_root.h)
  const Motion* used = &clip.motion;
  if (find_body_root({&clip.motion}) != s.body_root) {
    folded = clip;
    if (fold_into_body_root(folded.motion, s.body_root)) used = &folded.motion;
  }
  const Motion& own = *used;
  BodyLayout body = analyse_body({&own});
  body.body_root = s.body_root;
  body.forward_local = s.body_forward_local;
  const Motion& ref = s.samples[s.reference];
  const std::vector<double> weights = pose_joint_weights(s.skeleton, s.body_root);
  const std::vector<Eigen::Quaterniond> refs = hemisphere_references(ref, 0);
  const PoseTrack track = make_pose_track(own, weights, refs, 0, n);
  int begin = 0, end = n;
  bool cut = false;
  if (s.cyclic) {
    const CycleSearch c = find_cycle(own, body, track);
    if (c.period_frames > 0 && c.end < n && c.end - c.begin >= 2)
      begin = c.begin, end = c.end, cut = true;
  }
  PoseTrack seg;
  seg.frames = track.frames.middleCols(begin, end - begin);
  const PoseTrack ref_track = make_pose_track(ref, weights, refs, 0, s.frames);
  const WarpPath path = dtw_align(pose_distance_matrix(ref_track, seg));
  const std::vector<double> warp_ref = fit_smooth_warp(warp_from_path(path, s.frames));
  std::vector<double> warp(s.frames);
  for (int k = 0; k < s.frames; ++k) warp[k] = begin + warp_ref[k];
  // The clip keeps its own duration, as the space's clips do.
  const double own_frame_time_s =
      own.frame_time_s *
      (cut ? double(end - begin) / s.frames : double(n - 1) / std::max(1, s.frames - 1));
  Motion m = resample_motion(own, warp, own_frame_time_s);
  to_common_frame(m, body, cut);
  make_hemisphere_consistent(m, refs);
  return m;
}

Result<SpaceProjector> make_space_projector(const Space& s, ProjectorSource source) {
  SpaceProjector p;
  p.basis = space_feature_basis(s);
  std::vector<const Motion*> clips;
  for (int i = 0; i < s.clip_count(); ++i) clips.push_back(&s.samples[i]);
  p.clip_features = feature_matrix(clips, p.basis);
  if (source == ProjectorSource::Stored && s.projection.stored()) {
    p.terms = s.projection;
    return p;
  }
  // The embedded samples: those placed after the ISOMAP to fill holes have no ISOMAP place.
  const int embedded = s.sample_count() - std::clamp(s.placed_samples, 0, s.sample_count());
  if (embedded > kMaxRebuiltProjectionSamples)
    return Error{"the space has no projection terms (an older space file, or more than " +
                 std::to_string(kMaxExactReembedSamples) +
                 " samples embedded by landmark ISOMAP) and re-running its "
                 "ISOMAP of " +
                 std::to_string(embedded) + " samples is refused (at most " +
                 std::to_string(kMaxRebuiltProjectionSamples) +
                 "); rebuild it with this version of manimo"};
  std::vector<const Motion*> ptrs;
  for (int i = 0; i < embedded; ++i) {
    if (!s.sample_ready(i)) return Error{"the space's dense samples are not replayed"};
    ptrs.push_back(&s.samples[i]);
  }
  p.features = feature_matrix(ptrs, p.basis);
  IsomapOptions o;
  o.dims = s.dims();
  if (s.parameters.epsilon > 0) {
    o.epsilon = s.parameters.epsilon;
  } else {
    o.neighbors = s.neighbors_used;
  }
  const Eigen::MatrixXd distances = pairwise_distances(p.features);
  auto iso = isomap(distances, o);
  if (!iso) return Error{"cannot rebuild the space's ISOMAP for projection: " + iso.error()};
  const Eigen::MatrixXd stored = s.coords.topRows(embedded);
  p.terms = make_projection_terms(*iso, distances, stored,
                                  choose_projection_pivots(p.features, distances, s.clip_count()));
  Eigen::RowVectorXd from_mean, to_mean;
  Eigen::MatrixXd rotation;
  procrustes_fit(iso->coords, stored, from_mean, to_mean, rotation);
  const Eigen::MatrixXd mapped =
      ((iso->coords.rowwise() - from_mean) * rotation).rowwise() + to_mean;
  p.fit_error = (mapped - stored).rowwise().norm().maxCoeff();
  p.rebuilt = true;
  return p;
}

namespace {

// The clip's k nearest embedded samples (or those within epsilon), found by the pivots'
// lower bounds (projection_terms.h), then the out-of-sample formula. `distance_to(i)` gives
// the clip's feature distance to embedded sample i >= clip_count, or nullopt when it cannot.
template <class DistanceTo>
Result<ClipProjection> project_feature(const Space& s, const SpaceProjector& p,
                                       const Eigen::VectorXd& feature, DistanceTo distance_to) {
  const ProjectionTerms& t = p.terms;
  const int n = t.samples, clips = s.clip_count();
  const Eigen::VectorXd clip_d = distances_to_rows(p.clip_features, feature);
  ClipProjection r;
  r.nearest_distance = std::numeric_limits<double>::infinity();
  for (int i = 0; i < clips; ++i)
    if (clip_d[i] < r.nearest_distance) r.nearest_distance = clip_d[i], r.nearest_clip = i;

  // lower[i] <= delta_i by the triangle inequality, less a margin for rounding.
  std::vector<double> lower(n, 0.0);
  for (Eigen::Index q = 0; q < t.pivot_distances.rows(); ++q) {
    const double dq = clip_d[t.pivots[q]];
    for (int i = 0; i < n; ++i)
      lower[i] = std::max(lower[i], std::abs(dq - t.pivot_distances(q, i)));
  }
  for (double& b : lower) b = b * (1 - 1e-9) - 1e-12;
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(),
            [&](int a, int b) { return lower[a] < lower[b] || (lower[a] == lower[b] && a < b); });
  std::vector<double> delta(n, -1.0);
  auto exact = [&](int i) -> Result<double> {
    if (delta[i] >= 0) return delta[i];
    const int j = same_motion_as(s, i);  // a copy's distance is its source's
    if (delta[j] < 0 && j < clips) delta[j] = clip_d[j];
    if (delta[j] < 0) {
      const std::optional<double> d = distance_to(j);
      if (!d) return Error{"the space's dense samples are not replayed"};
      ++r.compared;
      delta[j] = *d;
    }
    return delta[i] = delta[j];
  };
  auto closer = [&](int a, int b) {
    return delta[a] < delta[b] || (delta[a] == delta[b] && a < b);
  };

  std::vector<int> via;
  const double epsilon = s.parameters.epsilon;
  if (epsilon > 0) {  // every sample within epsilon (the nearest one when none is)
    for (int i : order) {
      if (lower[i] > epsilon) break;
      auto d = exact(i);
      if (!d) return Error{d.error()};
      if (*d <= epsilon) via.push_back(i);
    }
  }
  if (via.empty()) {
    const int k = epsilon > 0 ? 1 : std::clamp(s.neighbors_used, 1, n);
    for (int i : order) {  // `via` stays sorted by closer(); its last is the k-th so far
      if (static_cast<int>(via.size()) == k && lower[i] > delta[via.back()]) break;
      auto d = exact(i);
      if (!d) return Error{d.error()};
      if (static_cast<int>(via.size()) == k && !closer(i, via.back())) continue;
      if (static_cast<int>(via.size()) == k) via.pop_back();
      via.insert(std::upper_bound(via.begin(), via.end(), i, closer), i);
    }
  }
  std::vector<double> start;
  for (int i : via) start.push_back(delta[i]);
  const Eigen::VectorXd g = geodesic_from_sources(t.graph, via, start);
  if (!g.allFinite()) return Error{"the space's projection graph is not connected"};
  const Eigen::VectorXd centred = g.array().square().matrix() - t.mean_sq_geodesic;
  r.coordinates = -0.5 * t.axis_weights.transpose() * centred + t.offset.transpose();
  return r;
}

}  // namespace

Result<ClipProjection> project_clip(const Space& s, const SpaceProjector& p,
                                    const SourceClip& clip) {
  auto prepared = prepare_clip_for_space(s, clip);
  if (!prepared) return Error{prepared.error()};
  const Eigen::VectorXd feature = motion_feature(*prepared, p.basis);
  auto r = project_feature(s, p, feature, [&](int i) -> std::optional<double> {
    if (p.rebuilt) return (p.features.row(i).transpose() - feature).norm();
    if (!s.sample_ready(i)) return std::nullopt;
    return (motion_feature(s.samples[i], p.basis) - feature).norm();
  });
  if (!r) return Error{(clip.file.empty() ? clip.name : clip.file) + ": " + r.error()};
  r->feature = feature;
  return r;
}

Result<ClipProjection> project_clip(Space& s, const SpaceProjector& p, const SourceClip& clip) {
  auto prepared = prepare_clip_for_space(s, clip);
  if (!prepared) return Error{prepared.error()};
  const Eigen::VectorXd feature = motion_feature(*prepared, p.basis);
  auto r = project_feature(s, p, feature, [&](int i) -> std::optional<double> {
    if (p.rebuilt) return (p.features.row(i).transpose() - feature).norm();
    if (!s.sample_ready(i)) replay_samples(s, {i});
    return (motion_feature(s.samples[i], p.basis) - feature).norm();
  });
  if (!r) return Error{(clip.file.empty() ? clip.name : clip.file) + ": " + r.error()};
  r->feature = feature;
  return r;
}

}  // namespace manimo
