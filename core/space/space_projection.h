// Placing a new clip in an existing space (`manimo project`): the clip is prepared like the
// space's clips (same skeleton check, one cycle when the space is cyclic, DTW time warp to
// the space's reference clip, L frames, common frame), its feature distances to the
// samples go through the ISOMAP out-of-sample extension (core/embed/projection.h), and the
// result is mapped into the space's stored coordinates. A space with projection terms
// (projection_terms.h: every space built or saved by this version) is projected from them
// in milliseconds; an older one has its ISOMAP re-run once, by make_space_projector().
#pragma once
#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/base/result.h"
#include "core/embed/features.h"
#include "core/embed/projection.h"
#include "core/prep/preprocess.h"
#include "core/space/projection_terms.h"
#include "core/space/space.h"

namespace manimo {

// The clip resampled to the space's frames, in the space's common frame. Errors: a
// skeleton that differs from the space's (names the clip and the first differing joint),
// fewer than 2 frames.
Result<Motion> prepare_clip_for_space(const Space& space, const SourceClip& clip);

// What projection needs of a space, computed once.
struct SpaceProjector {
  FeatureBasis basis;
  Eigen::MatrixXd clip_features;  // one row per source clip
  ProjectionTerms terms;          // the space's own, or made by re-running its ISOMAP
  // Re-run only (a space without terms, or ProjectorSource::Rebuild): every embedded sample's
  // feature, and max |re-run coords mapped onto the space - stored coords| (should be ~0).
  bool rebuilt = false;
  Eigen::MatrixXd features;
  double fit_error = 0;
};

// Stored: the space's terms when it has them, else a re-run. Rebuild: always re-run ISOMAP
// of the embedded samples (what older versions did; the reference the stored terms are
// checked against). A re-run needs every sample replayed and is refused for spaces past
// kMaxRebuiltProjectionSamples (n^2 memory), naming the limit.
enum class ProjectorSource { Stored, Rebuild };
constexpr int kMaxRebuiltProjectionSamples = 5000;
Result<SpaceProjector> make_space_projector(const Space& space,
                                            ProjectorSource source = ProjectorSource::Stored);

struct ClipProjection {
  Eigen::VectorXd coordinates;
  int nearest_clip = -1;        // the source clip nearest in feature distance
  double nearest_distance = 0;  // that feature distance (pose distance, radians RMS)
  int compared = 0;             // dense samples whose feature distance was computed
  Eigen::VectorXd feature;      // the prepared clip's motion_feature() (projector's basis)
};
// Errors: those of prepare_clip_for_space(); with the const form, a space whose samples
// are pending (Space::pending); the other form replays the ones it needs.
Result<ClipProjection> project_clip(const Space& space, const SpaceProjector& projector,
                                    const SourceClip& clip);
Result<ClipProjection> project_clip(Space& space, const SpaceProjector& projector,
                                    const SourceClip& clip);

// Orthogonal Procrustes with translation: rotation/reflection R and means so that
// (from - mean(from)) R + mean(to) best matches `to` (rows correspond).
void procrustes_fit(const Eigen::MatrixXd& from, const Eigen::MatrixXd& to,
                    Eigen::RowVectorXd& from_mean, Eigen::RowVectorXd& to_mean,
                    Eigen::MatrixXd& rotation);

}  // namespace manimo
