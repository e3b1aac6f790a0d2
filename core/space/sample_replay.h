// Replaying a space's dense samples on demand. A space file stores each dense sample as a
// recipe (a blend of earlier samples); a command that needs only a few of them (synthesis at
// one point, the nearest samples of a projected clip) replays those and the samples their
// recipes use instead of all of them: one synthesis in the 2000-sample walk space replays
// about 6 of its 2069 dense samples.
#pragma once
#include <Eigen/Core>
#include <vector>

#include "core/base/result.h"
#include "core/space/space.h"
#include "core/space/synthesis.h"

namespace manimo {

// Replays the pending samples among `wanted` and those their recipes need (Space::pending),
// with the same blends in the same order as rebuild_dense_samples(), so the motions are
// the very same. Indices out of range are ignored.
void replay_samples(Space& space, const std::vector<int>& wanted);

// The sample whose motion sample i's is: i itself, or, when i's recipe copies one earlier
// sample (a weight of 1 after normalisation: blend_motions() then copies it), that one's,
// followed down to a sample that is not a copy. Lets a caller that only compares motions
// skip replaying copies.
int same_motion_as(const Space& space, int i);

// Replays every pending sample; afterwards space.pending is empty.
void replay_all_samples(Space& space);

// synthesize(space, point, options) on a space whose samples may be pending: the k nearest
// samples are replayed first.
Result<SynthesisResult> synthesize_replaying(Space& space, const Eigen::VectorXd& point,
                                             const SynthesisOptions& options = {});

}  // namespace manimo
