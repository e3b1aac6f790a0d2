// The whole space pipeline: clips -> preprocessing (paper section 1) -> features and
// ISOMAP of the clips (section 2) -> dense resampling in that space (section 3.1) ->
// ISOMAP re-embedding of all samples (the final space). Runs on the editor's worker
// thread: reports progress and stops early, with the error "build cancelled", when
// `cancel` becomes true.
#pragma once
#include <atomic>
#include <string>
#include <vector>

#include "core/base/result.h"
#include "core/embed/features.h"
#include "core/prep/preprocess.h"
#include "core/space/space.h"
#include "core/space/space_file.h"

namespace manimo {

// What happened, for the CLI summary and the editor's status line.
struct BuildStats {
  double seconds = 0;
  double preprocess_s = 0, embed_s = 0, resample_s = 0, reembed_s = 0;
  long candidates = 0;           // resampling candidates drawn
  double threshold = 0;          // eq. (3) tau at the end of the last pass
  double initial_threshold = 0;  // and at its start
  int shrinks = 0;
  bool hit_time_limit = false;
  bool stalled = false;
};

// Bumped whenever build_space gives different output for the same clips and parameters,
// so spaces cached under a key of those (the editor's demo spaces) are rebuilt.
// 2: dense samples blend the starting samples over their Delaunay triangulation.
// 3: smooth time warp, each clip's own timing, body root by majority.
constexpr int kSpaceBuilderRevision = 3;

// Errors: bad parameters (validate_space_parameters), anything preprocessing or ISOMAP
// reports (too few clips, mismatched skeletons, a disconnected epsilon graph...), cancel.
// `dense`: DenseSamples::OnDemand leaves the dense samples' motions pending (Space::pending,
// as a space loaded that way; sample_replay.h makes them), for callers that only save the
// space: their features are taken from blends that are not kept (sample_features.h). The
// space is otherwise the same, and so is its file, byte for byte.
Result<Space> build_space(const std::vector<SourceClip>& clips, const SpaceParameters& parameters,
                          const ProgressFn& progress = {},
                          const std::atomic<bool>* cancel = nullptr, BuildStats* stats = nullptr,
                          DenseSamples dense = DenseSamples::Replay);

// The feature basis of a space: joint weights and per-joint reference rotations of its
// source clips (the same basis serves clips, dense samples and out-of-sample clips).
FeatureBasis space_feature_basis(const Space& space);

// Rotates/reflects `coords` (centred) so its first clip_coords.rows() rows best match
// `clip_coords` (orthogonal Procrustes, no scaling): the final space keeps the clips where the
// clips-only embedding put them, up to the change of shape, instead of an arbitrary MDS
// sign/rotation.
Eigen::MatrixXd align_to_clips(const Eigen::MatrixXd& coords, const Eigen::MatrixXd& clip_coords);

// One line naming the first bad parameter, or ok.
Status validate_space_parameters(const SpaceParameters& parameters);

}  // namespace manimo
