#include "core/space/clip_blend.h"

#include <algorithm>

namespace manimo {

namespace {

// Adds `scale` x sample `index`'s clip weights into `total` (dense over samples; the
// entries above clip_count are scratch). Recipes refer only to earlier samples, so pushing
// weight down from the highest index reaches the clips in one sweep.
void add_clip_weights(const Space& space, int index, double scale, std::vector<double>& total) {
  const int n = space.clip_count();
  total[index] += scale;
  for (int i = index; i >= n; --i) {
    if (total[i] == 0.0) continue;
    const SampleRecipe& recipe = space.recipes[i - n];
    for (size_t k = 0; k < recipe.sources.size(); ++k)
      total[recipe.sources[k]] += total[i] * recipe.weights[k];
    total[i] = 0.0;
  }
}

}  // namespace

std::vector<double> clip_weights_of_sample(const Space& space, int index) {
  std::vector<double> total(space.sample_count(), 0.0);
  add_clip_weights(space, index, 1.0, total);
  total.resize(space.clip_count());
  return total;
}

std::vector<ClipWeight> expanded_clip_weights(const Space& space, const std::vector<int>& samples,
                                              const std::vector<double>& weights, int keep) {
  const int n = space.clip_count();
  int highest = -1;
  for (int s : samples) highest = std::max(highest, s);
  std::vector<double> total(std::max(highest + 1, n), 0.0);
  // Highest sample first, so each sweep finds only its own chain still to push down.
  std::vector<size_t> order(samples.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(),
            [&](size_t a, size_t b) { return samples[a] > samples[b]; });
  for (size_t i : order)
    if (weights[i] > 0.0) add_clip_weights(space, samples[i], weights[i], total);

  std::vector<ClipWeight> clips;
  for (int c = 0; c < n; ++c)
    if (total[c] > 0.0) clips.push_back({c, total[c]});
  std::stable_sort(clips.begin(), clips.end(),
                   [](const ClipWeight& a, const ClipWeight& b) { return a.weight > b.weight; });
  if (keep > 0 && clips.size() > static_cast<size_t>(keep)) {
    const double next = clips[keep].weight;
    clips.resize(keep);
    double left = 0.0;
    for (ClipWeight& c : clips) left += (c.weight -= next);
    if (!(left > 0.0)) {
      for (ClipWeight& c : clips) c.weight = 1.0;  // all tied with the next: share equally
    } else {
      clips.erase(std::remove_if(clips.begin(), clips.end(),
                                 [](const ClipWeight& c) { return !(c.weight > 0.0); }),
                  clips.end());
    }
  }
  double sum = 0.0;
  for (const ClipWeight& c : clips) sum += c.weight;
  for (ClipWeight& c : clips) c.weight /= sum;
  return clips;
}

}  // namespace manimo
