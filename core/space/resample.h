// Dense resampling (paper section 3.1): fills the low-dimensional space with new samples,
// each a random convex blend of the d+1 samples nearest to a random point.
//
// Loop, until the set has `target_samples` samples, the time limit passes, or the caller
// cancels:
//   1. draw p uniformly in the bounding box of the current samples' coordinates;
//   2. take the d+1 samples nearest to p among the samples the pass started from (the
//      clips, in a one-pass build; a nanoflann KD-tree over them); draw p again unless they
//      span a Delaunay simplex of those samples (no other one inside their circumsphere;
//      such a p counts as a rejected candidate);
//   3. draw weights uniform on the simplex (normalised Exp(1) variables);
//   4. y = sum w_i y_i; accept y if eq. (3) holds, then make the motion with the same
//      weights (eq. 5 blend of the d+1 motions) and add both.
// Why the starting samples and not the growing set: a blend of nearby dense samples is a
// blend of blends, whose weights drift toward local averages of many clips, so the dense
// set never holds the plain two-clip blends along the edges between neighbouring clips.
// Why Delaunay: the d+1 nearest samples of different points p give overlapping simplices,
// so one place gets samples made from different sources: different motions side by side.
// Delaunay simplices tile the hull: every place has one recipe, and the dense set is a
// piecewise-linear blend of the starting samples (in 1-D: of adjacent samples).
// docs/space_engine.md has the measured effect of both rules.
// Eq. (3) as implemented ("the new point must be far enough from the existing samples"):
//   min_j |y - y_j| >= tau,   tau = lambda * s_N,
//   s_N = Gamma(1 + 1/d) / (omega_d * N / V)^(1/d)
// s_N is the mean nearest-neighbour spacing that N samples spread uniformly at random
// over the region would have (Poisson process of density N/V; omega_d = volume of the
// unit d-ball; d = 2: s_N = 0.5 * sqrt(V / N)). V is the region new samples can reach:
// every new point is a convex combination of existing ones, so it stays inside the convex
// hull of the starting samples; V is that hull's area for d = 2, its length for d = 1, and
// for d >= 3 a Monte Carlo estimate (the box fraction inside the samples' supporting
// slabs along 128 fixed directions: a slight over-estimate of the hull). With
// lambda = 1 about 2.8 N points would fit in 2-D if candidates covered the hull evenly
// (random sequential packing). They do not: a candidate lies between the d+1 samples
// nearest to p, so empty concave parts of the hull fill slowly, and a real set (the walks:
// style clusters) can run out of room before N. So when `patience` candidates in a row
// are rejected, tau shrinks by 10 % and the loop goes on (ResampleStats::threshold is the
// final tau, initial_threshold the first). lambda thus sets how far apart the samples
// start and how evenly they spread (larger: more even, more shrinking; smaller: crowding).
// The loop ends at N, at the time limit, on cancel, or after `max_idle_tries` rejections
// in a row (a safety net). Valid lambda: [0.5, 3]. Seeded with std::mt19937_64: same
// inputs and seed give the same set.
#pragma once
#include <Eigen/Core>
#include <atomic>
#include <cstdint>
#include <vector>

#include "core/base/result.h"
#include "core/motion/motion.h"
#include "core/motion/motion_blend.h"
#include "core/prep/preprocess.h"
#include "core/space/space.h"

namespace manimo {

struct ResampleOptions {
  int target_samples = 0;  // N: total samples wanted (existing ones included)
  double lambda = 1.0;     // eq. (3)
  double time_limit_s = 30.0;
  std::uint64_t seed = 1;
  long patience = 2000;          // rejections in a row before tau shrinks by 10 %
  long max_idle_tries = 100000;  // stop when this many candidates in a row are rejected
  // > 0: only the first start_samples rows are the pass's starting samples (blended, step 2);
  // all rows still count for eq. (3). 0: every row (a build's pass). Live re-embedding
  // (live_reembed.h) adds samples to a one-pass set this way: blends of the clips alone.
  int start_samples = 0;
  // The space's kept effector (effector_blend.h): the new motions follow their sources'
  // blended effector trajectories, as synthesis will. Disabled: eq. (5) alone.
  EffectorChain effector;
};

struct ResampleStats {
  int accepted = 0;
  long candidates = 0;
  double threshold = 0.0;          // tau of eq. (3) at the end
  double initial_threshold = 0.0;  // lambda * s_N
  int shrinks = 0;                 // times tau shrank by 10 %
  double seconds = 0.0;
  bool reached_target = false;
  bool hit_time_limit = false;
  bool stalled = false;  // max_idle_tries rejections in a row
  bool cancelled = false;
};

constexpr double kMinLambda = 0.5, kMaxLambda = 3.0;
constexpr int kMaxResampleDims = 10;  // as SpaceParameters::dims

// The largest dense set a build accepts (see validate_resample).
constexpr int kMaxDenseSamples = 10000;

// Errors: lambda outside [0.5, 3]; d outside [1, 10]; fewer than d+1 samples;
// target_samples > kMaxDenseSamples.
Status validate_resample(const ResampleOptions& options, int samples, int dims);

// Grows `coords` (one row per sample), `samples` and `recipes` (one per new sample; its
// sources index `samples`). `samples` may be empty, then only coordinates are made (tests).
Result<ResampleStats> dense_resample(Eigen::MatrixXd& coords, std::vector<Motion>& samples,
                                     std::vector<SampleRecipe>& recipes, const BodyRoot& body_root,
                                     const ResampleOptions& options,
                                     const ProgressFn& progress = {},
                                     const std::atomic<bool>* cancel = nullptr);

// Mean distance from each row to its nearest other row.
double mean_nearest_spacing(const Eigen::MatrixXd& coords);
// V of eq. (3): convex hull length (d = 1) or area (d = 2); Monte Carlo estimate (d >= 3).
double reachable_volume(const Eigen::MatrixXd& coords);
// s_N of eq. (3).
double uniform_nearest_spacing(double volume, int samples, int dims);

}  // namespace manimo
