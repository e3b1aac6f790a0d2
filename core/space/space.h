// A semantic space: everything needed to reopen it without the source clips. Samples
// [0, clips.size()) are the preprocessed source clips; the rest are the dense samples made
// by resampling (paper section 3.1), each a blend of earlier samples given by its recipe.
// `coords` is the final space (the ISOMAP re-embedding of all samples) where synthesis
// happens.
#pragma once
#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "core/motion/clip_convention.h"
#include "core/motion/motion.h"
#include "core/motion/motion_blend.h"
#include "core/motion/root_motion.h"
#include "core/prep/preprocess.h"
#include "core/space/effector_blend.h"
#include "core/space/projection_terms.h"

namespace manimo {

// What `manimo build` was asked for (stored so `info` can report it and a rebuild can
// repeat it). 0 for neighbors/frames means "chosen automatically"; the values actually
// used are in Space (neighbors_used, frames).
struct SpaceParameters {
  int dims = 2;
  int neighbors = 0;
  double epsilon = 0.0;
  int samples = 0;  // target total sample count N; <= clip count: no resampling
  double lambda = 1.0;
  double time_limit_s = 30.0;
  int frames = 0;
  CycleMode cycle = CycleMode::Auto;
  std::uint64_t seed = 1;
  int passes = 1;  // resampling passes; the set is re-embedded between passes
  // The joint whose blended trajectory every blend keeps (effector_blend.h), by name; "":
  // eqs. (4)-(5) alone. Stored from file version 5.
  std::string keep_effector;
};

// One source clip as the space remembers it.
struct SpaceClip {
  std::string name;       // file stem
  std::string file;       // path it was read from
  std::string label;      // style label derived from the name (e.g. "active"), may be ""
  int source_frames = 0;  // frame count of the source file
  int cycle_begin = 0, cycle_end = 0;  // source frames kept by preprocessing
  std::vector<double> warp;            // per space frame, the source frame it samples
};

// A dense sample as a convex blend of earlier samples (indices < its own index).
struct SampleRecipe {
  std::vector<int> sources;
  std::vector<double> weights;  // > 0, sum 1
};

// Valid when: samples.size() == coords.rows() == clips.size() + recipes.size(); every
// sample has `frames` frames and `skeleton`; coords has `parameters.dims` columns (or the
// dims actually used) and finite values; recipe i (sample clips.size()+i) refers only to
// earlier samples.
struct Space {
  SpaceParameters parameters;
  Skeleton skeleton;
  double frame_time_s = 1.0 / 30.0;
  int frames = 0;
  int body_root = 0;
  Eigen::Vector3d body_forward_local = Eigen::Vector3d::UnitZ();  // see motion_blend.h BodyRoot
  int reference = 0;    // the medoid clip preprocessing warped the others to
  bool cyclic = false;  // preprocessing cut one cycle per clip
  std::vector<SpaceClip> clips;
  std::vector<SampleRecipe> recipes;
  std::vector<Motion> samples;  // clips first, then dense samples (recomputed from recipes)
  int file_version = 0;         // the version of the file it was decoded from; 0: built, not read

  Eigen::MatrixXd coords;                 // final space: one row per sample
  Eigen::MatrixXd clip_coords;            // the ISOMAP of the clips alone (where resampling began)
  Eigen::MatrixXd resample_coords;        // each sample's low-dim point when it was made
  std::vector<double> residual_variance;  // final embedding, d = 1..5
  std::vector<double> clip_residual_variance;  // clips-only embedding, d = 1..5
  int neighbors_used = 0;                      // k of the final ISOMAP graph
  std::vector<std::string> notes;  // e.g. "graph had 2 components at k=4; raised k to 6"
  // The first clip's file convention: synthesised clips are exported in it (BVH).
  ClipConvention source_convention;
  // The last `placed_samples` samples fill holes in the hull after the final ISOMAP
  // (space_coverage.h): their coordinates are placed, not embedded, so projecting a clip
  // into the space uses the samples before them.
  int placed_samples = 0;
  // What projecting a clip needs without re-running ISOMAP (projection_terms.h): made by the
  // builder, stored from file version 4; none (projection.samples == 0) for older files.
  ProjectionTerms projection;
  // Dense samples not replayed yet, for a space loaded with DenseSamples::OnDemand
  // (space_file.h): samples[i] is an empty motion while pending[i] (sample_replay.h replays
  // them). Empty when every sample is there.
  std::vector<bool> pending;
  // Derived (not stored): max_nearest_spacing(coords), set by the builder and on load.
  // Synthesis flags points farther than this from every sample as outside the data.
  double max_spacing = 0.0;
  // Derived (not stored): parameters.keep_effector resolved (disabled when ""), and each
  // sample's effector trajectory in its body frame (effector_blend.h; empty when the space
  // keeps no effector, an entry empty while its sample is pending).
  EffectorChain effector;
  std::vector<EffectorTrack> effector_tracks;
  // Derived (not stored): each ready sample's body-root track (sample_root_tracks.h), made
  // by the builder, on load, after replaying and by live re-embedding, so synthesis need not
  // derive its sources' tracks on every call. An entry that is missing or whose frame count
  // is not its sample's is not used; code that replaces a ready sample's motion in place
  // must clear its entry.
  std::vector<RootMotion> root_tracks;

  int dims() const { return static_cast<int>(coords.cols()); }
  BodyRoot body() const { return BodyRoot(body_root, body_forward_local); }
  int clip_count() const { return static_cast<int>(clips.size()); }
  int sample_count() const { return static_cast<int>(samples.size()); }
  int embedded_count() const { return sample_count() - placed_samples; }
  bool sample_ready(int i) const { return pending.empty() || !pending[i]; }
};

// Replays the recipes: fills samples[clip_count()..] from the clips' motions (all of them;
// sample_replay.h replays only some). Requires samples.size() >= clip_count().
void rebuild_dense_samples(Space& space);

// Ok when `space` satisfies the validity rules above, else the first violation. Checks
// the clips' motions, not the dense samples (those are derived from the recipes).
Status validate_space(const Space& space);

// The largest distance from any sample to its nearest other sample in `coords`: points
// farther than this from every sample are flagged as outside the data.
double max_nearest_spacing(const Eigen::MatrixXd& coords);

// Style label of a clip from its file stem: the stem without a trailing "_NNN" take
// number and without the prefix shared by all stems ("dataset-2_walk_active_001" among
// the walks -> "active").
std::vector<std::string> labels_from_names(const std::vector<std::string>& names);

}  // namespace manimo
