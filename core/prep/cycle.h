// Cycle extraction for cyclic motions (walks, runs): the gait period from the pose
// self-similarity of the clip, and one complete cycle starting at a fixed gait phase (the
// frame where the left foot is furthest ahead of the right, i.e. left heel strike), taken
// from the steady inner part of the clip (Bandai walks start and end near standstill): of the
// cycles there, the one whose end pose best returns to its start pose.
#pragma once
#include <string>
#include <vector>

#include "core/motion/motion.h"
#include "core/motion/pose_distance.h"
#include "core/prep/common_frame.h"

namespace manimo {

struct CycleOptions {
  double min_period_s = 0.4;
  double max_period_s = 2.0;
  // A clip is periodic when D(T) / V <= this (D, V: see CycleSearch::self_similarity).
  double max_self_similarity = 0.3;
  // Gait test: the left-right foot separation along the heading must swing by at least this
  // fraction of the body root's height above the feet (a standing clip barely moves its feet).
  double min_stride_fraction = 0.1;
};

// What the search found in one clip.
struct CycleSearch {
  bool cyclic = false;       // periodic, and (when feet are known) the feet alternate
  double period_frames = 0;  // sub-frame estimate; 0 when no period fits in the clip
  // D(T) / V at the period: D(T) = mean squared pose distance between frames t and t + T over
  // the steady frames, V = mean squared distance between two steady frames. 0 = perfectly
  // periodic; about 1 = no better than random frame pairs.
  double self_similarity = 1;
  int begin = 0;  // the cycle: source frames [begin, end); frame `end` exists and starts the
  int end = 0;    // next cycle (so the cycle loops onto it)
  bool phase_from_feet = false;   // begin is a left-foot event (else a steady middle frame)
  std::vector<int> phase_events;  // left-foot-ahead maxima in the clip
  std::string reason;             // when !cyclic: why
};

// Frames where the body moves steadily: the body root's horizontal speed, averaged over about
// one second, is at least 60 % of its 80th percentile. All frames when the clip barely travels.
std::vector<char> steady_frames(const Motion& motion, int body_root);

// D(T) for T = t_min..t_max (index T - t_min); +inf where fewer than T frame pairs count.
std::vector<double> period_curve(const PoseTrack& track, const std::vector<char>& steady, int t_min,
                                 int t_max);

// Per frame: (left foot - right foot) . body forward direction (horizontal), in motion units.
// Empty when the feet are unknown.
std::vector<double> gait_phase_signal(const Motion& motion, const BodyLayout& body);

// `track`: the whole clip's pose track (make_pose_track over [0, frame_count)).
CycleSearch find_cycle(const Motion& motion, const BodyLayout& body, const PoseTrack& track,
                       const CycleOptions& options = {});

// The cycle length that best closes the loop from `begin`: argmin over T in
// [0.85, 1.15] * period of the mean squared pose distance between frames begin + k and
// begin + T + k (k = -1..1), with begin + T < frame_count. 0 when nothing fits.
int closing_cycle_length(const PoseTrack& track, int begin, double period_frames);

}  // namespace manimo
