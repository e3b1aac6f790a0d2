// The feature columns of a space's samples without keeping the dense samples' motions.
// `manimo build` saves the clips' motions and the dense samples' recipes only, yet its
// re-embedding needs every sample's feature: a pending dense sample (Space::pending) is
// blended from its recipe into a scratch motion, its feature taken and the motion dropped.
// The 2069 dense samples of the 2000-sample walk space held 85 MB of motion, and their
// fresh pages were most of the build's page faults.
#pragma once
#include <Eigen/Core>

#include "core/base/progress.h"
#include "core/embed/features.h"
#include "core/space/space.h"

namespace manimo {

// feature_columns(motion_pointers(space.samples), basis, cancel), the very same numbers: a
// pending sample's feature is that of the motion replay_samples() would make. Pending
// samples whose recipes use pending samples (a build's later passes) get those replayed
// first; the others stay pending.
Eigen::MatrixXd sample_feature_columns(Space& space, const FeatureBasis& basis,
                                       CancelFlag cancel = nullptr);

}  // namespace manimo
