// `manimo eval`: how well a space reproduces motions it was not built from, against the
// obvious alternatives (the nearest clip, the nearest dense sample, the space without dense
// resampling), and how clean its motions are (warp rate, jitter, foot skating, loop seam,
// root speed and cadence, coverage of the clips' hull, style structure).
#pragma once
#include <Eigen/Core>
#include <atomic>
#include <string>
#include <vector>

#include "core/base/result.h"
#include "core/eval/motion_metrics.h"
#include "core/prep/preprocess.h"
#include "core/space/space.h"
#include "core/space/space_coverage.h"

namespace manimo {

struct EvalOptions {
  SpaceParameters parameters;   // of every space built
  int synthesis_neighbors = 4;  // k of eq. (4)
  int clip_blend = 0;           // SynthesisOptions::clip_blend, for both spaces
  bool leave_one_out = false;   // each clip held out of a space of the others
  int coverage_grid = 200;      // grid x grid points over the clips' bounding box (2-D spaces)
  // Held-out clips land where `manimo project` puts them: the ISOMAP point refined to where
  // synthesis is nearest the clip (core/control/projection_refine.h), in both spaces; false:
  // the ISOMAP point itself.
  bool refine_projection = true;
};

// One held-out clip: DTW joint errors (motion_metrics.h) against the raw clip of the motion
// synthesised at its projected point and of the baselines.
struct HeldOutResult {
  std::string name, label;
  Eigen::VectorXd point;         // projected coordinates (refined, unless turned off)
  Eigen::VectorXd isomap_point;  // the ISOMAP out-of-sample point it started from
  bool outside = false;          // synthesis flagged the point as outside the data
  double synthesis_error = 0;
  double nearest_clip_error = 0;    // the space's clip nearest to the point
  double nearest_sample_error = 0;  // the space's sample (clip or dense) nearest to the point
  double no_resampling_error = 0;   // synthesis at the point projected into the clips-only space
  std::string nearest_clip;
  bool nearest_style_matches = false;  // nearest clip's label == the held-out clip's
  // The synthesised motion against the weighted blend (its clip weights) of its sources' raw
  // values: ratios, 1 = equal.
  double jitter_ratio = 0;        // body-frame joint acceleration
  double world_jitter_ratio = 0;  // world-space joint acceleration
  double speed_ratio = 0;         // body root speed
  double cadence_ratio = 0;       // cycles per second (1 / duration for one-shot motions)
  double foot_skating = 0;        // synthesised toe speed in contact, units/s
  double seam_ratio = 0;          // loop_seam_ratio of the synthesised cycle (cyclic spaces)
};

// A prepared clip of the space built from all clips, against its raw source.
struct PreparedResult {
  std::string name;
  WarpRate rate;
  double jitter_ratio = 0, world_jitter_ratio = 0;
  double speed_ratio = 0, cadence_ratio = 0;
  double foot_skating = 0, raw_foot_skating = 0;
  double seam_ratio = 0, raw_seam_ratio = 0;
};

struct EvalReport {
  int clip_count = 0;
  int sample_count = 0;  // of the space built from all clips
  int frames = 0;
  bool cyclic = false;
  std::vector<HeldOutResult> held_out;
  std::vector<PreparedResult> prepared;
  Coverage coverage;      // of the space built from all clips (2-D spaces)
  int style_matches = 0;  // clips whose nearest clip in that space has their label
  int labelled_clips = 0;
  double residual_variance = 0;  // of that space at its dims
  std::vector<std::string> notes;
};

// Means over held-out clips, and the share of them where synthesis beats the nearest clip.
struct EvalTotals {
  double synthesis_error = 0, nearest_clip_error = 0, nearest_sample_error = 0,
         no_resampling_error = 0;
  double synthesis_wins = 0;  // fraction with synthesis_error < nearest_clip_error
  double style_1nn = 0;       // fraction with nearest_style_matches
  double jitter_ratio = 0, world_jitter_ratio = 0, speed_ratio_worst = 0, cadence_ratio_worst = 0;
  double prepared_jitter_ratio = 0, prepared_world_jitter_ratio = 0;
  int frozen = 0, skipped = 0;
  double rate_min = 0, rate_max = 0;  // over prepared clips: extremes of step / mean step
};
EvalTotals eval_totals(const EvalReport& report);

// Builds the space of `clips` (and, for leave-one-out, one per held-out clip) and measures.
// `holdout`: clips that are never in a space. Errors: whatever building, projecting or
// synthesising reports (names the clip), no held-out clip (neither holdout nor
// leave_one_out), cancel.
Result<EvalReport> evaluate(const std::vector<SourceClip>& clips,
                            const std::vector<SourceClip>& holdout, const EvalOptions& options,
                            const ProgressFn& progress = {},
                            const std::atomic<bool>* cancel = nullptr);

}  // namespace manimo
