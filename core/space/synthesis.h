// Synthesis at a point of the space (paper section 3.2): the k nearest samples, weights by
// eq. (4), blend by eq. (5).
//
// Eq. (4): with D_1 <= ... <= D_k the distances from p to its k nearest samples,
//   w_i = 1/D_i - 1/D_k,   then normalised to sum 1.
// The k-th neighbour gets weight 0, so the result changes continuously as neighbours
// enter and leave the k-set. Special cases: D_1 == 0 (p on a sample) returns that sample;
// all k distances equal (every w_i = 0, including k = 1) gives uniform weights.
#pragma once
#include <Eigen/Core>
#include <vector>

#include "core/base/result.h"
#include "core/motion/motion.h"
#include "core/motion/motion_blend.h"
#include "core/space/clip_blend.h"
#include "core/space/space.h"

namespace manimo {

struct SynthesisOptions {
  int neighbors = 4;  // k; clamped to the sample count
  // 0: eq. (5) over the k samples (the paper). M > 0: the samples' recipes expanded to clip
  // weights and the M largest blended (core/space/clip_blend.h; needs the Space overload).
  int clip_blend = 0;
};

struct SynthesisResult {
  Motion motion;                  // in the source skeleton's layout, ready for BVH export
  std::vector<int> neighbors;     // sample indices, nearest first
  std::vector<double> weights;    // eq. (4) normalised, same order as neighbors
  double nearest_distance = 0;    // from p to the nearest sample
  bool outside_data = false;      // nearest_distance exceeds the space's largest sample spacing
  std::vector<ClipWeight> clips;  // with clip_blend: the clips blended, largest weight first
};

// Eq. (4) on ascending distances; returns normalised weights (same length).
std::vector<double> interpolation_weights(const std::vector<double>& ascending_distances);

// The k nearest rows of `coords` to `point`, nearest first (ties: lower index first).
void nearest_samples(const Eigen::MatrixXd& coords, const Eigen::VectorXd& point, int k,
                     std::vector<int>& indices, std::vector<double>& distances);

// Errors: a point with the wrong number of coordinates or non-finite values; k < 1;
// clip_blend < 0, or > 0 without the Space (no recipes to expand).
// `outside_spacing`: threshold for outside_data (max_nearest_spacing(coords); <= 0: never).
Result<SynthesisResult> synthesize(const Eigen::MatrixXd& coords,
                                   const std::vector<Motion>& samples, const BodyRoot& body_root,
                                   const Eigen::VectorXd& point, const SynthesisOptions& options,
                                   double outside_spacing = 0.0);
Result<SynthesisResult> synthesize(const Space& space, const Eigen::VectorXd& point,
                                   const SynthesisOptions& options = {});
// The same into `out`, whose buffers are reused: a caller that synthesises again and again
// (the editor while the point is dragged, the benchmark) keeps one result and saves
// allocating and first touching a new motion each call. On error `out` is unchanged.
Status synthesize_into(const Space& space, const Eigen::VectorXd& point,
                       const SynthesisOptions& options, SynthesisResult& out);

}  // namespace manimo
