#include "core/space/synthesis.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "core/motion/motion_blend.h"

namespace manimo {

std::vector<double> interpolation_weights(const std::vector<double>& d) {
  const size_t k = d.size();
  std::vector<double> w(k, 0.0);
  if (k == 0) return w;
  if (d[0] <= 0.0) {
    w[0] = 1.0;
    return w;
  }
  double total = 0.0;
  for (size_t i = 0; i < k; ++i) {
    w[i] = std::max(0.0, 1.0 / d[i] - 1.0 / d[k - 1]);
    total += w[i];
  }
  if (!(total > 0.0)) {
    std::fill(w.begin(), w.end(), 1.0 / static_cast<double>(k));
    return w;
  }
  for (double& x : w) x /= total;
  return w;
}

void nearest_samples(const Eigen::MatrixXd& coords, const Eigen::VectorXd& point, int k,
                     std::vector<int>& indices, std::vector<double>& distances) {
  const int n = static_cast<int>(coords.rows());
  k = std::min(k, n);
  std::vector<std::pair<double, int>> all(n);
  for (int i = 0; i < n; ++i) all[i] = {(coords.row(i).transpose() - point).squaredNorm(), i};
  std::partial_sort(all.begin(), all.begin() + k, all.end());
  indices.resize(k);
  distances.resize(k);
  for (int i = 0; i < k; ++i) {
    indices[i] = all[i].second;
    distances[i] = std::sqrt(all[i].first);
  }
}

Result<SynthesisResult> synthesis_weights(const Eigen::MatrixXd& coords, int sample_count,
                                          const Eigen::VectorXd& point,
                                          const SynthesisOptions& options, double outside_spacing) {
  if (point.size() != coords.cols())
    return Error{"the point has " + std::to_string(point.size()) +
                 " coordinates but the space has " + std::to_string(coords.cols()) + " dimensions"};
  if (!point.allFinite()) return Error{"the point has a non-finite coordinate"};
  if (options.neighbors < 1)
    return Error{"the neighbour count must be at least 1 (got " +
                 std::to_string(options.neighbors) + ")"};
  if (options.clip_blend < 0)
    return Error{"the clip blend count must be at least 0 (got " +
                 std::to_string(options.clip_blend) + ")"};
  if (coords.rows() == 0 || sample_count != coords.rows()) return Error{"the space has no samples"};
  SynthesisResult r;
  std::vector<double> distances;
  nearest_samples(coords, point, options.neighbors, r.neighbors, distances);
  r.weights = interpolation_weights(distances);
  r.nearest_distance = distances[0];
  r.outside_data = outside_spacing > 0.0 && r.nearest_distance > outside_spacing;
  return r;
}

void rest_pose_at_start(Motion& m) {
  // The rest pose stands where the animation starts (the sources' OFFSETs are wherever the
  // first clip began, metres away), so a tool showing both shows one figure.
  if (m.frame_count <= 0) return;
  Skeleton skeleton = m.skeleton();
  for (int j = 0; j < m.joint_count(); ++j)
    if (skeleton.joints[j].has_position_channels()) skeleton.joints[j].offset = m.translation(0, j);
  m.set_skeleton(std::move(skeleton));
}

Result<SynthesisResult> synthesize(const Eigen::MatrixXd& coords,
                                   const std::vector<Motion>& samples, const BodyRoot& body_root,
                                   const Eigen::VectorXd& point, const SynthesisOptions& options,
                                   double outside_spacing) {
  if (options.clip_blend > 0)
    return Error{"blending clips needs the space's recipes (synthesize(const Space&, ...))"};
  auto weighed =
      synthesis_weights(coords, static_cast<int>(samples.size()), point, options, outside_spacing);
  if (!weighed) return weighed;
  SynthesisResult& r = *weighed;
  // Only the neighbours with weight take part (the k-th has weight 0 by eq. 4).
  std::vector<const Motion*> used;
  std::vector<double> used_w;
  for (size_t i = 0; i < r.neighbors.size(); ++i)
    if (r.weights[i] > 0.0) {
      used.push_back(&samples[r.neighbors[i]]);
      used_w.push_back(r.weights[i]);
    }
  blend_motions(used, used_w, body_root, r.motion);
  rest_pose_at_start(r.motion);
  return weighed;
}

Result<SynthesisResult> synthesize(const Space& space, const Eigen::VectorXd& point,
                                   const SynthesisOptions& options) {
  if (options.clip_blend <= 0)
    return synthesize(space.coords, space.samples, space.body(), point, options, space.max_spacing);
  auto weighed =
      synthesis_weights(space.coords, space.sample_count(), point, options, space.max_spacing);
  if (!weighed) return weighed;
  SynthesisResult& r = *weighed;
  r.clips = expanded_clip_weights(space, r.neighbors, r.weights, options.clip_blend);
  std::vector<const Motion*> used;
  std::vector<double> used_w;
  for (const ClipWeight& c : r.clips) {
    used.push_back(&space.samples[c.clip]);
    used_w.push_back(c.weight);
  }
  blend_motions(used, used_w, space.body(), r.motion);
  rest_pose_at_start(r.motion);
  return weighed;
}

}  // namespace manimo
