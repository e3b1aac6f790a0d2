// Time warping (Park et al. 2004): align a clip to a reference with dynamic time warping on
// the joint-weighted pose distance, then resample it at fractional source frames with
// quaternion slerp (rotations) and lerp (translations).
#pragma once
#include <utility>
#include <vector>

#include "core/motion/motion.h"
#include "core/motion/pose_distance.h"

namespace manimo {

// A monotonic alignment from (0, 0) to (reference frames - 1, clip frames - 1).
struct WarpPath {
  std::vector<std::pair<int, int>> pairs;  // (reference frame, clip frame), in order
  double cost = 0;                         // accumulated (weighted) pose distance
  // true: Sakoe-Chiba symmetric P = 1 slope constraint (local slope between 1/2 and 2);
  // false: the lengths differ by more than that allows, so plain steps were used.
  bool slope_limited = true;
};

// `distance`: reference frames x clip frames pose distances (not squared).
WarpPath dtw_align(const Eigen::MatrixXd& distance);

// Per reference frame, the mean clip frame it is matched with (non-decreasing); the first and
// last reference frames map exactly to the first and last clip frames.
std::vector<double> warp_from_path(const WarpPath& path, int reference_frames);

// Linear interpolation of a per-frame warp at fractional position u (clamped to its range).
double sample_warp(const std::vector<double>& warp, double u);

// A motion whose frame k is `motion` sampled at fractional frame source_frames[k]:
// slerp of each joint's rotation between the two neighbouring frames, lerp of translations.
Motion resample_motion(const Motion& motion, const std::vector<double>& source_frames,
                       double frame_time_s);

// Flips quaternion signs (same rotations) so that each joint's frame 0 lies in the hemisphere
// of references[joint] and every later frame in the hemisphere of the frame before it.
void make_hemisphere_consistent(Motion& motion, const std::vector<Eigen::Quaterniond>& references);

}  // namespace manimo
