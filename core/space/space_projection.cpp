#include "core/space/space_projection.h"

#include <Eigen/SVD>
#include <algorithm>
#include <limits>

#include "core/embed/features.h"
#include "core/embed/isomap.h"
#include "core/motion/pose_distance.h"
#include "core/prep/body_root.h"
#include "core/prep/common_frame.h"
#include "core/prep/cycle.h"
#include "core/prep/time_warp.h"
#include "core/prep/warp_fit.h"
#include "core/space/space_builder.h"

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

Result<SpaceProjector> make_space_projector(const Space& s) {
  SpaceProjector p;
  p.basis = space_feature_basis(s);
  // The embedded samples: those placed after the ISOMAP to fill holes have no ISOMAP place.
  const int embedded = s.sample_count() - std::clamp(s.placed_samples, 0, s.sample_count());
  std::vector<const Motion*> ptrs;
  for (int i = 0; i < embedded; ++i) ptrs.push_back(&s.samples[i]);
  p.features = feature_matrix(ptrs, p.basis);
  IsomapOptions o;
  o.dims = s.dims();
  if (s.parameters.epsilon > 0) {
    o.epsilon = s.parameters.epsilon;
  } else {
    o.neighbors = s.neighbors_used;
  }
  auto iso = isomap(pairwise_distances(p.features), o);
  if (!iso) return Error{"cannot rebuild the space's ISOMAP for projection: " + iso.error()};
  p.model = make_projection_model(*iso);
  const Eigen::MatrixXd stored = s.coords.topRows(embedded);
  procrustes_fit(iso->coords, stored, p.from_mean, p.to_mean, p.rotation);
  const Eigen::MatrixXd mapped =
      ((iso->coords.rowwise() - p.from_mean) * p.rotation).rowwise() + p.to_mean;
  p.fit_error = (mapped - stored).rowwise().norm().maxCoeff();
  return p;
}

Result<ClipProjection> project_clip(const Space& s, const SpaceProjector& p,
                                    const SourceClip& clip) {
  auto prepared = prepare_clip_for_space(s, clip);
  if (!prepared) return Error{prepared.error()};
  const Eigen::VectorXd feature = motion_feature(*prepared, p.basis);
  const Eigen::VectorXd d = distances_to_rows(p.features, feature);
  auto point = project_out_of_sample(p.model, d);
  if (!point) return Error{(clip.file.empty() ? clip.name : clip.file) + ": " + point.error()};
  ClipProjection r;
  r.coordinates =
      (((point->coords.transpose() - p.from_mean) * p.rotation) + p.to_mean).transpose();
  r.nearest_distance = std::numeric_limits<double>::infinity();
  for (int i = 0; i < s.clip_count(); ++i)
    if (d[i] < r.nearest_distance) r.nearest_distance = d[i], r.nearest_clip = i;
  return r;
}

}  // namespace manimo
