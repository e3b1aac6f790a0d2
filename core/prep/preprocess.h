// Preprocessing (paper section 1): brings clips of one motion type into a common frame,
// cuts one cycle of cyclic motions, and time-warps all clips to a common pace and length.
#pragma once
#include <Eigen/Core>
#include <functional>
#include <string>
#include <vector>

#include "core/base/progress.h"
#include "core/base/result.h"
#include "core/motion/motion.h"
#include "core/motion/source_clip.h"

namespace manimo {

enum class CycleMode { Auto, None };

struct PreprocessOptions {
  CycleMode cycle = CycleMode::Auto;
  int frames = 0;               // common length L; 0 = the reference (medoid) clip's length
  CancelFlag cancel = nullptr;  // set: preprocess stops between clips (kCancelledError)
};

// A clip after preprocessing: `motion` has exactly PreparedSet::frames frames, starts at the
// origin facing +Z, and has the set's skeleton.
struct PreparedClip {
  std::string name;
  std::string file;
  Motion motion;
  int cycle_begin = 0;  // the source frames that were kept: [cycle_begin, cycle_end)
  int cycle_end = 0;
  std::vector<double> warp;  // per output frame, the (fractional) source frame it samples
  // Extension: what the cycle search found. period_s = 0 when the clip was kept whole.
  // For a cut cycle, warp values lie in [cycle_begin, cycle_end]: source frame cycle_end
  // (the next cycle's first frame) is only used to interpolate the cycle's last instants.
  bool cut_cycle = false;
  double period_s = 0.0;
  double self_similarity = 0.0;  // cycle.h: 0 = perfectly periodic, ~1 = no periodicity
};

// Valid when every clip has `frames` frames and the same skeleton.
struct PreparedSet {
  Skeleton skeleton;
  double frame_time_s = 1.0 / 30.0;
  int frames = 0;
  int reference = 0;  // index of the medoid clip every other clip was warped to
  int body_root = 0;  // the topmost joint that moves (Bandai: Hips under a static joint_Root)
  std::vector<PreparedClip> clips;
  // Extension. The body root's forward axis in its own local frame (heading = yaw of
  // body-root orientation * body_forward_local); see core/prep/common_frame.h,
  // core/motion/root_motion.h.
  Eigen::Vector3d body_forward_local = Eigen::Vector3d::UnitZ();
  bool cyclic = false;             // true when one cycle per clip was cut
  std::vector<std::string> notes;  // human-readable decisions (e.g. a clip kept whole)
};

// Steps: body analysis (common_frame.h) -> one cycle per clip (cycle.h) -> medoid reference
// -> DTW + slerp resampling to L frames (time_warp.h) -> common frame (origin, facing +Z).
// Errors: fewer than 3 clips; a clip shorter than 2 frames; skeletons that differ (the
// message names both files and the first differing joint).
Result<PreparedSet> preprocess(const std::vector<SourceClip>& clips,
                               const PreprocessOptions& options, const ProgressFn& progress = {});

// Brings one more clip into an existing set the way preprocess() brought the set's own clips
// (for out-of-sample projection): common frame, one cycle at the same phase when `cyclic`,
// DTW to the set's prepared reference motion (PreparedSet::clips[reference].motion, whose
// frame count and frame time the result takes), quaternion hemispheres of that reference.
// Errors: a clip shorter than 2 frames; a skeleton that differs from the reference's.
Result<PreparedClip> prepare_like(const SourceClip& clip, const Motion& reference, int body_root,
                                  const Eigen::Vector3d& body_forward_local, bool cyclic);

}  // namespace manimo
