// Live re-embedding (the editor's k, lambda and sample sliders; `manimo reembed`): a built
// space embedded again with another ISOMAP k (or epsilon), eq. (3) lambda or sample count
// N, from what its build already made, in tens of milliseconds instead of a full build.
//
// prepare_live_space does the expensive part once: it makes as many dense samples again
// (the pool: the build's samples, then extra ones resampled from the clips at the pool's
// size, seed + 1, so that lambda can choose among more than N and N can grow), and the
// feature distances between all of them, the projection pivots' exact distances, and each
// sample's spacing when it was made. live_reembed then only
//   1. picks the dense samples (lambda, N): the pool is re-filtered with eq. (3) in the
//      order it was made (the build's samples first): sample i is kept when its point (where
//      resampling made it) is at least tau * r_i from every clip and every sample kept
//      before it, until N samples are kept. tau = lambda * s_N as in resample.h;
//      r_i = min(1, m_i / tau_built), m_i its distance to the nearest sample made before it
//      (clips, built, extra): the 10 % shrinks of tau the build went through, scaled to the new
//      tau, so the space's own lambda and N keep exactly its samples. When the made samples run out
//      before N, tau shrinks by 10 % (up to kLiveMaxShrinks times) and the rest are filtered again,
//      as resampling shrinks it; the kept samples keep their build order;
//   2. runs ISOMAP of the clips and of the kept samples on the cached distances with the
//      new k or epsilon, aligns the dense set onto the clips (align_to_clips), makes the
//      projection terms and fills the hull's holes (fill_hull_holes), as build_space does.
// What equals a full build: with the space's own lambda and N (any k or epsilon) the kept
// samples are the built ones, so with its own k too the result is the built space; a space
// without dense samples is exactly build_space with the new k. What differs: a full build
// with another k, lambda or N resamples from scratch (new samples, made from the clips'
// embedding at that k), while here the samples stay the ones made at the space's k, filtered
// by the rule above; a lambda below the build's keeps the build's samples (they are far
// enough apart), and N beyond the pool keeps what is there (a note says so);
// such results carry a note naming the space's build parameters. Only one-pass builds
// re-filter their samples (a later pass makes samples in another embedding); k and epsilon
// work on any space of at most kMaxExactReembedSamples samples.
// An explicit k (or epsilon) whose graph is disconnected is an error (the editor keeps the
// space it shows), not raised as build_space raises it; k = 0 (automatic) raises as there.
#pragma once
#include <Eigen/Core>
#include <memory>
#include <vector>

#include "core/base/progress.h"
#include "core/base/result.h"
#include "core/space/projection_terms.h"
#include "core/space/space.h"

namespace manimo {

constexpr int kLiveMaxShrinks = 20;

// Valid when made by prepare_live_space from `base` (which must not change afterwards). The
// pool is base's first `embedded` samples (clips, then the dense samples; placed ones
// excluded) followed by the extra samples; distances and made cover the whole pool,
// pivot_distances too, spacing_scale its dense part. Never changed by live_reembed, so
// several may run on it at once.
struct LiveSpace {
  std::shared_ptr<const Space> base;
  int embedded = 0;           // base's clips + dense samples (placed samples excluded)
  std::vector<Motion> extra;  // the extra samples (blends of the clips)...
  std::vector<SampleRecipe> extra_recipes;  // ...and their recipes
  Eigen::MatrixXd made;                     // each pool sample's point where resampling made it
  Eigen::MatrixXd distances;                // the pool's feature distances
  ProjectionPivots pivots;                  // among the clips, with exact distances to the pool
  std::vector<double> spacing_scale;        // r_i per dense pool sample (see the header)
  double volume = 0;                        // V of eq. (3) over the clips' embedding
  double built_threshold = 0;               // tau of the base's own lambda and N
  bool can_filter = false;                  // lambda and N can change (a one-pass resampled build)
  std::string why_not_filter;               // else why not, one line
  double prepare_s = 0;                     // what preparing took
  int pool() const { return static_cast<int>(made.rows()); }
};

// The pool's size for a build of `clips` clips and N = `samples`: as many dense samples again
// (kLivePoolFactor times the build's), within kMaxExactReembedSamples.
constexpr int kLivePoolFactor = 2;
int live_pool_target(int clips, int samples);

// Errors: a space with pending samples, more than kMaxExactReembedSamples embedded samples,
// cancellation.
Result<LiveSpace> prepare_live_space(std::shared_ptr<const Space> base,
                                     CancelFlag cancel = nullptr);

// What one re-embedding did.
struct LiveStats {
  double seconds = 0, select_s = 0, isomap_s = 0, coverage_s = 0;
  int kept = 0;          // dense samples kept
  int available = 0;     // dense samples made by the build
  double threshold = 0;  // tau the filter ended with (0 without one)
};

// The space with `params`: its neighbors, epsilon, lambda and samples are used; dims,
// frames, cycle, seed, passes and time limit must be the base's. Errors (one line each):
// bad parameters (validate_space_parameters), a parameter only a full build can change,
// lambda or N on a space that cannot re-filter (why_not_filter), a disconnected graph at an
// explicit k or epsilon, cancellation.
Result<Space> live_reembed(const LiveSpace& live, const SpaceParameters& params,
                           CancelFlag cancel = nullptr, LiveStats* stats = nullptr);

// The dense samples (indices into the base's samples) eq. (3)'s filter keeps at lambda and
// N, in order (step 1 above); the threshold it used in `threshold`.
std::vector<int> live_dense_selection(const LiveSpace& live, double lambda, int samples,
                                      double* threshold = nullptr);

}  // namespace manimo
