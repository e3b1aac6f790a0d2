// Refining where a clip lands in a space (`manimo project`, `manimo eval`). The ISOMAP
// out-of-sample extension (core/space/space_projection.h) places a clip by its feature
// distances to the samples; synthesis at that point can still be far from the clip, because
// two dimensions cannot keep every distance (residual variance) and the dense samples'
// embedding moves with the resampling's seed. Refinement starts there and moves the point to
// where synthesis (eqs. 4-5, the options given) is nearest the clip in the space's own feature
// distance: a Nelder-Mead search inside the samples' bounding box. It is the point an animator
// wants ("where does the space make this motion?"); the ISOMAP point is kept beside it.
#pragma once
#include <Eigen/Core>

#include "core/base/result.h"
#include "core/embed/features.h"
#include "core/space/space.h"
#include "core/space/synthesis.h"

namespace manimo {

struct RefinedPoint {
  Eigen::VectorXd coordinates;
  double distance_before = 0;  // feature distance of synthesis at the start point to the clip
  double distance_after = 0;   // the same at `coordinates` (never above distance_before)
  int evaluations = 0;         // syntheses made
};

// `clip_feature`: motion_feature() of the clip prepared for the space, with `basis` (the
// projector's). Pending samples are replayed as the search needs them. Errors: those of
// synthesis at the start point (a point of the wrong dimension, a space without samples).
Result<RefinedPoint> refine_projected_point(Space& space, const FeatureBasis& basis,
                                            const Eigen::VectorXd& clip_feature,
                                            const Eigen::VectorXd& start,
                                            const SynthesisOptions& options = {},
                                            int max_evaluations = 200);
// The same on a space whose samples are all made (errors on pending ones).
Result<RefinedPoint> refine_projected_point(const Space& space, const FeatureBasis& basis,
                                            const Eigen::VectorXd& clip_feature,
                                            const Eigen::VectorXd& start,
                                            const SynthesisOptions& options = {},
                                            int max_evaluations = 200);

}  // namespace manimo
