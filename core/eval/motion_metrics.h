// Yardsticks of motion fidelity that do not depend on the space engine's own choices: joint
// positions in the body's frame, a subsequence DTW joint error between a synthesised cycle
// and a raw clip, joint acceleration (jitter), frozen and skipped warp steps, foot skating,
// the loop seam, root speed and cadence. Units: the data's (Bandai: cm) and seconds.
#pragma once
#include <Eigen/Core>
#include <vector>

#include "core/motion/motion.h"
#include "core/motion/motion_blend.h"

namespace manimo {

// Per frame, the positions of the body root and every joint below it, with the body root's
// horizontal position subtracted and its heading turned to +Z (height kept). Frame-major.
// Comparing two motions in this frame needs no global alignment: it is "heading aligned".
struct BodyFramePositions {
  int frames = 0;
  int joints = 0;                          // joints kept (the body root's subtree)
  std::vector<Eigen::Vector3d> positions;  // [frame * joints + joint]
  const Eigen::Vector3d& at(int frame, int joint) const {
    return positions[static_cast<size_t>(frame) * joints + joint];
  }
};
// Frames [begin, end) of `motion` (end < 0: to the last frame).
BodyFramePositions body_frame_positions(const Motion& motion, const BodyRoot& body, int begin = 0,
                                        int end = -1);

// Mean over candidate frames of the mean joint distance to the matched target frame, along
// the best monotone match of the whole candidate to a stretch of the target (subsequence
// DTW: free start and end in the target; each candidate frame matches one target frame, the
// target advances 0, 1 or 2 frames per candidate frame, never 0 twice in a row, so the local
// rate stays within 1/2 and 2). Falls back to matching the whole target when it is too
// short. `cyclic`: the candidate is one loop and may start at any of its frames.
struct JointErrorMatch {
  double error = 0;      // data units (cm for Bandai)
  int target_begin = 0;  // the matched stretch [target_begin, target_end]
  int target_end = 0;
  int candidate_shift = 0;  // the loop's start frame when cyclic
};
JointErrorMatch subsequence_joint_error(const BodyFramePositions& candidate,
                                        const BodyFramePositions& target, bool cyclic);

// Mean over joints and interior frames of |second difference| / frame_time^2 (units/s^2).
// `loop`: frames wrap around (a cycle), so the seam counts as well.
double mean_joint_acceleration(const BodyFramePositions& p, double frame_time_s, bool loop);
// The same on world positions of the body root's subtree (no heading or root removed).
double mean_world_joint_acceleration(const Motion& motion, const BodyRoot& body, int begin, int end,
                                     bool loop);

// Steps of a warp (output frame -> fractional source frame) against its mean step.
struct WarpRate {
  double mean_step = 0;                 // source frames per output frame
  double min_ratio = 0, max_ratio = 0;  // smallest and largest step / mean_step
  int frozen = 0;                       // steps below 0.6 x mean_step
  int skipped = 0;                      // steps above 1.6 x mean_step
};
// `closing`: the source frame the step after the last output frame reaches (a cut cycle's
// end); < 0 when the warp is not a loop.
WarpRate warp_rate(const std::vector<double>& warp, double closing);

// Mean horizontal speed of a foot joint over the frames it is in contact (its height within
// `contact_cm` of its lowest height in the motion), units/s; 0 when never in contact.
double foot_skating_speed(const Motion& motion, int foot_joint, int begin, int end,
                          double contact_cm = 2.0);

// Seam of a loop: the joint step (body frame) from the last frame back to the first,
// divided by the mean of the steps just before and after it. ~1 for a seamless loop.
double loop_seam_ratio(const BodyFramePositions& p);

// Horizontal speed of the body root from frame `first` to frame `last` (straight-line
// displacement over (last - first) frame times), units/s.
double root_speed(const Motion& motion, const BodyRoot& body, int first, int last);

}  // namespace manimo
