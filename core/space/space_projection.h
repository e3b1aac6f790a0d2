// Placing a new clip in an existing space (`manimo project`): the clip is prepared like the
// space's clips (same skeleton check, one cycle when the space is cyclic, DTW time warp to
// the space's reference clip, L frames, common frame), its feature distances to all
// samples go through the ISOMAP out-of-sample extension (core/embed/projection.h), and the
// result is mapped into the space's stored coordinates.
#pragma once
#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/base/result.h"
#include "core/embed/features.h"
#include "core/embed/projection.h"
#include "core/prep/preprocess.h"
#include "core/space/space.h"

namespace manimo {

// The clip resampled to the space's frames, in the space's common frame. Errors: a
// skeleton that differs from the space's (names the clip and the first differing joint),
// fewer than 2 frames.
Result<Motion> prepare_clip_for_space(const Space& space, const SourceClip& clip);

// What projection needs of a space, computed once (features and geodesics of all samples).
struct SpaceProjector {
  Eigen::MatrixXd features;  // one row per embedded sample (Space::placed_samples)
  FeatureBasis basis;
  ProjectionModel model;
  // Maps the re-computed embedding onto space.coords: x_space = (x - from_mean) * rotation +
  // to_mean.
  Eigen::RowVectorXd from_mean, to_mean;
  Eigen::MatrixXd rotation;
  double fit_error = 0;  // max |mapped recomputed coords - stored coords| (should be ~0)
};
Result<SpaceProjector> make_space_projector(const Space& space);

struct ClipProjection {
  Eigen::VectorXd coordinates;
  int nearest_clip = -1;        // the source clip nearest in feature distance
  double nearest_distance = 0;  // that feature distance (pose distance, radians RMS)
};
Result<ClipProjection> project_clip(const Space& space, const SpaceProjector& projector,
                                    const SourceClip& clip);

// Orthogonal Procrustes with translation: rotation/reflection R and means so that
// (from - mean(from)) R + mean(to) best matches `to` (rows correspond).
void procrustes_fit(const Eigen::MatrixXd& from, const Eigen::MatrixXd& to,
                    Eigen::RowVectorXd& from_mean, Eigen::RowVectorXd& to_mean,
                    Eigen::MatrixXd& rotation);

}  // namespace manimo
