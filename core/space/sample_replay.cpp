#include "core/space/sample_replay.h"

#include <algorithm>
#include <memory>

#include "core/base/huge_pages.h"
#include "core/motion/motion_blend.h"
#include "core/motion/root_motion.h"
#include "core/space/effector_blend.h"
#include "core/space/sample_root_tracks.h"

namespace manimo {
namespace {

// Replays the samples marked in `needed` (and pending) in index order; each source's root
// track is the space's cached one or computed once, not once per recipe that uses it.
// Afterwards the replayed samples get their cached tracks too.
void replay_marked(Space& space, const std::vector<bool>& needed) {
  const int n0 = space.clip_count();
  const BodyRoot body = space.body();
  std::vector<std::unique_ptr<RootMotion>> tracks(space.samples.size());
  std::vector<const Motion*> sources;
  std::vector<const RootMotion*> source_tracks;
  for (int i = n0; i < space.sample_count(); ++i) {
    if (!needed[i] || space.sample_ready(i)) continue;
    const SampleRecipe& r = space.recipes[i - n0];
    sources.clear();
    source_tracks.clear();
    for (int s : r.sources) {
      const RootMotion* cached = cached_root_track(space, s);
      if (!cached && !tracks[s])
        tracks[s] = std::make_unique<RootMotion>(
            root_motion_of(space.samples[s], body.joint, body.forward_local));
      sources.push_back(&space.samples[s]);
      source_tracks.push_back(cached ? cached : tracks[s].get());
    }
    // Sized before it is written so a long motion can get huge pages: 4 KB page faults are
    // most of the cost of replaying long clips (a 10,000-frame copy: 9 MB).
    Motion& out = space.samples[i];
    const size_t count = static_cast<size_t>(space.frames) * space.skeleton.joint_count();
    out.rotations.resize(count);
    out.translations.resize(count);
    advise_huge_pages(out.rotations.data(), count * sizeof(Eigen::Quaterniond));
    advise_huge_pages(out.translations.data(), count * sizeof(Eigen::Vector3d));
    blend_motions(sources, r.weights, body, out, source_tracks);
    if (space.effector.enabled()) {
      // A space that keeps an effector makes its samples as synthesis does (effector_blend.h).
      keep_space_effector(space, r.sources, r.weights, out);
      space.effector_tracks.resize(space.samples.size());
      space.effector_tracks[i] = effector_track(out, space.effector);
    }
    if (!space.pending.empty()) space.pending[i] = false;
  }
  update_root_tracks(space);
}

}  // namespace

int same_motion_as(const Space& space, int i) {
  const int n0 = space.clip_count();
  while (i >= n0 && i < space.sample_count()) {
    const SampleRecipe& r = space.recipes[i - n0];
    double total = 0.0;  // as blend_motions() normalises
    for (double w : r.weights) total += w;
    int copied = -1;
    for (size_t k = 0; k < r.weights.size() && copied < 0; ++k)
      if (r.weights[k] / total == 1.0) copied = r.sources[k];
    if (copied < 0) break;
    i = copied;
  }
  return i;
}

void rebuild_dense_samples(Space& space) {
  space.samples.resize(space.clips.size() + space.recipes.size());
  space.pending.assign(space.samples.size(), false);
  for (size_t i = space.clips.size(); i < space.samples.size(); ++i) space.pending[i] = true;
  replay_all_samples(space);
}

void replay_all_samples(Space& space) {
  if (space.pending.empty()) return;
  replay_marked(space, std::vector<bool>(space.samples.size(), true));
  space.pending.clear();
}

void replay_samples(Space& space, const std::vector<int>& wanted) {
  if (space.pending.empty()) return;
  const int n0 = space.clip_count();
  std::vector<bool> needed(space.samples.size(), false);
  int last = -1;
  for (int i : wanted)
    if (i >= 0 && i < space.sample_count()) needed[i] = true, last = std::max(last, i);
  // Recipes refer only to earlier samples: one backward pass collects what they use.
  for (int i = last; i >= n0; --i)
    if (needed[i] && !space.sample_ready(i))
      for (int s : space.recipes[i - n0].sources) needed[s] = true;
  replay_marked(space, needed);
  if (std::none_of(space.pending.begin(), space.pending.end(), [](bool p) { return p; }))
    space.pending.clear();
}

Result<SynthesisResult> synthesize_replaying(Space& space, const Eigen::VectorXd& point,
                                             const SynthesisOptions& options) {
  // Blending clips reads no dense sample's motion (clip_blend.h).
  if (!space.pending.empty() && point.size() == space.dims() && point.allFinite() &&
      options.neighbors >= 1 && options.clip_blend <= 0) {
    std::vector<int> nearest;
    std::vector<double> distances;
    nearest_samples(space.coords, point, std::min(options.neighbors, space.sample_count()), nearest,
                    distances);
    replay_samples(space, nearest);
  }
  return synthesize(space, point, options);
}

}  // namespace manimo
