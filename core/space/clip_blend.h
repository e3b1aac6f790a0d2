// Synthesis over the clips themselves: the eq. (4) weights of the k nearest samples, each
// sample's recipe expanded down to the clips it blends, then the `keep` largest clip weights.
//
// Why: a dense sample blends the d+1 clips around it (section 3.1), so eq. (5) over k dense
// samples is, in the paper's linear reading, one weighted sum of clips. Blending those clips
// directly costs `keep` sources whatever k is, so a wide k (which predicts held-out walks
// better, docs/EVALUATION.md) stays as cheap as the paper's k = 4.
//
// Truncation keeps continuity the way eq. (4) does: the (keep+1)-th largest clip weight is
// subtracted from the `keep` largest, so a clip leaving the kept set does so at weight 0.
#pragma once
#include <vector>

#include "core/space/space.h"

namespace manimo {

struct ClipWeight {
  int clip = 0;
  double weight = 0;
};

// The clip weights of sample `index` (its recipe expanded down to the clips), dense over
// space.clip_count(). A clip's own weights are its unit vector.
std::vector<double> clip_weights_of_sample(const Space& space, int index);

// Sum_i weights[i] * clip_weights_of_sample(samples[i]), then the `keep` largest (ties: lower
// clip first) minus the next largest, normalised to sum 1, largest first. keep <= 0 keeps all.
// When the subtraction leaves nothing (all kept equal the next), the kept clips share equally.
std::vector<ClipWeight> expanded_clip_weights(const Space& space, const std::vector<int>& samples,
                                              const std::vector<double>& weights, int keep);

}  // namespace manimo
