// A smooth, strictly increasing time warp fitted to a DTW alignment. DTW paths are
// staircases: held on one source frame for several output frames, then jumping ahead, so a
// clip resampled along them freezes and skips (measured on the 35 Bandai walks: 172 of
// 1155 output steps below 0.6x the mean rate, 74 above 1.6x, joint acceleration 2.1x the
// raw clips'). The fit keeps the alignment's timing where it is smooth and replaces the
// staircase by a gently varying rate:
//
//   minimise  sum_i (w_i - a_i)^2 + smoothness * sum_i (s_i - s_{i-1})^2
//   over the steps s_i = w_{i+1} - w_i, with min_rate * r <= s_i <= max_rate * r,
//   w_0 = a_0 and w_{n-1} = a_{n-1} (r = the mean step),
//
// a slope-limited least-squares fit (a the per-frame DTW warp). `loop`: the warp is one
// cycle, so the rate is also smooth across the seam (s_0 next to s_{n-2}). Solved by
// accelerated projected gradient on the steps; the projection onto {box, fixed sum} is a
// clamp of a common shift found by bisection.
#pragma once
#include <vector>

namespace manimo {

struct WarpFitOptions {
  double min_rate = 0.7;     // of the mean step
  double max_rate = 1.4;     // of the mean step
  double smoothness = 16.0;  // weight of the squared change of rate
  bool loop = false;
  int iterations = 400;
  // Up to this many frames the fit forms its n x n Hessian; longer warps use a matrix-free
  // form (O(n) memory and time per iteration; the same minimiser up to rounding).
  int dense_frames = 512;
};

// `alignment`: per output frame the source frame (fractional, non-decreasing); its first and
// last values are kept. Returns a warp of the same length. Fewer than 3 frames, or an
// alignment that does not advance, are returned unchanged.
std::vector<double> fit_smooth_warp(const std::vector<double>& alignment,
                                    const WarpFitOptions& options = {});

}  // namespace manimo
