#include "core/space/sample_features.h"

#include <algorithm>
#include <memory>
#include <vector>

#include "core/base/huge_pages.h"
#include "core/base/parallel_for.h"
#include "core/motion/motion_blend.h"
#include "core/motion/root_motion.h"
#include "core/space/effector_blend.h"
#include "core/space/sample_replay.h"

namespace manimo {

Eigen::MatrixXd sample_feature_columns(Space& space, const FeatureBasis& basis, CancelFlag cancel) {
  const int n = space.sample_count(), n0 = space.clip_count();
  if (n == 0) return Eigen::MatrixXd(0, 0);
  std::vector<int> pending_sources;
  for (int i = n0; i < n; ++i)
    if (!space.sample_ready(i))
      for (int s : space.recipes[i - n0].sources)
        if (!space.sample_ready(s)) pending_sources.push_back(s);
  if (!pending_sources.empty()) replay_samples(space, pending_sources);

  // Each source's root track once, as replay_samples() does.
  const BodyRoot body = space.body();
  std::vector<std::unique_ptr<RootMotion>> tracks(static_cast<size_t>(n));
  for (int i = n0; i < n; ++i)
    if (!space.sample_ready(i))
      for (int s : space.recipes[i - n0].sources)
        if (!tracks[s])
          tracks[s] = std::make_unique<RootMotion>(
              root_motion_of(space.samples[s], body.joint, body.forward_local));

  const int size = basis.feature_size(space.samples[0].frame_count);
  Eigen::MatrixXd by_column(size, n);
  advise_huge_pages(by_column.data(), sizeof(double) * by_column.size());
  // A task blends its samples one after the other into one scratch motion, whose memory
  // stays warm.
  constexpr int kPerTask = 32;
  const int tasks = (n + kPerTask - 1) / kPerTask;
  parallel_for(
      tasks,
      [&](int t) {
        Motion scratch;
        std::vector<const Motion*> from;
        std::vector<const RootMotion*> from_tracks;
        for (int i = t * kPerTask; i < std::min(n, (t + 1) * kPerTask); ++i) {
          if (cancel_requested(cancel)) return;
          const Motion* m = &space.samples[i];
          if (!space.sample_ready(i)) {
            const SampleRecipe& r = space.recipes[i - n0];
            from.clear();
            from_tracks.clear();
            for (int s : r.sources) {
              from.push_back(&space.samples[s]);
              from_tracks.push_back(tracks[s].get());
            }
            blend_motions(from, r.weights, body, scratch, from_tracks);
            // As replay_samples() makes it: a space that keeps an effector keeps it here too.
            if (space.effector.enabled()) keep_space_effector(space, r.sources, r.weights, scratch);
            m = &scratch;
          }
          const Eigen::VectorXd f = motion_feature(*m, basis);
          const Eigen::Index k = std::min<Eigen::Index>(f.size(), size);
          by_column.col(i).head(k) = f.head(k);
          by_column.col(i).tail(size - k).setZero();
        }
      },
      n >= 256 ? default_thread_count() : 1);
  if (cancel_requested(cancel)) by_column.setZero();
  return by_column;
}

}  // namespace manimo
