#include "core/space/synthesis.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "core/motion/motion_blend.h"
#include "core/motion/root_motion.h"
#include "core/space/effector_blend.h"
#include "core/space/sample_root_tracks.h"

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
  k = std::max(0, std::min(k, n));
  // The k best (squared distance, index) pairs so far, in order (ties by index, as a sort of
  // the pairs would give): one pass, nothing allocated, and a sample farther than the k-th
  // costs one comparison. It runs once a synthesis, over every sample.
  indices.resize(k);
  distances.resize(k);
  if (k == 0) return;
  const bool two_dims = coords.cols() == 2;
  const auto square = [](double x) { return x * x; };
  int kept = 0;
  for (int i = 0; i < n; ++i) {
    // The plane (nearly every space) without the general expression's overhead: the same sum.
    const double d2 = two_dims ? square(coords(i, 0) - point[0]) + square(coords(i, 1) - point[1])
                               : (coords.row(i).transpose() - point).squaredNorm();
    if (kept == k && !(d2 < distances[k - 1])) continue;  // ties keep the lower index
    int at = kept < k ? kept++ : k - 1;
    for (; at > 0 && d2 < distances[at - 1]; --at) {
      distances[at] = distances[at - 1];
      indices[at] = indices[at - 1];
    }
    distances[at] = d2;
    indices[at] = i;
  }
  for (double& d : distances) d = std::sqrt(d);
}

namespace {

// The rest pose stands where the animation starts (the sources' OFFSETs are wherever the
// first clip began, metres away), so a tool showing both shows one figure.
void rest_pose_at_start(Motion& m) {
  if (m.frame_count == 0) return;
  Skeleton skeleton = m.skeleton();
  for (int j = 0; j < m.joint_count(); ++j)
    if (skeleton.joints[j].has_position_channels()) skeleton.joints[j].offset = m.translation(0, j);
  m.set_skeleton(std::move(skeleton));
}

// Eq. (5) over the neighbours with weight (the k-th has weight 0 by eq. 4), each source's
// root track from `cached_track(i)` (nullptr: derived from the motion, as blend_motions
// would), into `out` (its buffers reused).
template <class CachedTrack>
void blend_neighbours(const std::vector<Motion>& samples, const BodyRoot& body_root,
                      const std::vector<int>& neighbors, const std::vector<double>& weights,
                      const CachedTrack& cached_track, Motion& out) {
  std::vector<const Motion*> used;
  std::vector<double> used_w;
  std::vector<const RootMotion*> used_tracks;
  std::vector<RootMotion> derived;
  derived.reserve(neighbors.size());  // used_tracks points into it
  for (size_t i = 0; i < neighbors.size(); ++i)
    if (weights[i] > 0.0) {
      const int s = neighbors[i];
      used.push_back(&samples[s]);
      used_w.push_back(weights[i]);
      const RootMotion* track = cached_track(s);
      if (!track) {
        derived.push_back(root_motion_of(samples[s], body_root.joint, body_root.forward_local));
        track = &derived.back();
      }
      used_tracks.push_back(track);
    }
  blend_motions(used, used_w, body_root, out, used_tracks);
}

// Checks the input, then the k nearest samples, their eq. (4) weights and the outside flag.
Status weigh_at(const Eigen::MatrixXd& coords, size_t sample_count, const Eigen::VectorXd& point,
                const SynthesisOptions& options, double outside_spacing, SynthesisResult& r) {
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
  if (coords.rows() == 0 || sample_count != static_cast<size_t>(coords.rows()))
    return Error{"the space has no samples"};
  std::vector<double> distances;
  nearest_samples(coords, point, options.neighbors, r.neighbors, distances);
  r.weights = interpolation_weights(distances);
  r.nearest_distance = distances[0];
  r.outside_data = outside_spacing > 0.0 && r.nearest_distance > outside_spacing;
  r.clips.clear();
  return ok_status();
}

template <class CachedTrack>
Status synthesize_at(const Eigen::MatrixXd& coords, const std::vector<Motion>& samples,
                     const BodyRoot& body_root, const Eigen::VectorXd& point,
                     const SynthesisOptions& options, double outside_spacing,
                     const CachedTrack& cached_track, SynthesisResult& r) {
  SynthesisResult weighed;
  if (Status w = weigh_at(coords, samples.size(), point, options, outside_spacing, weighed); !w)
    return w;
  r.neighbors = std::move(weighed.neighbors);
  r.weights = std::move(weighed.weights);
  r.nearest_distance = weighed.nearest_distance;
  r.outside_data = weighed.outside_data;
  r.clips.clear();
  blend_neighbours(samples, body_root, r.neighbors, r.weights, cached_track, r.motion);
  rest_pose_at_start(r.motion);
  return ok_status();
}

const RootMotion* no_cached_track(int) { return nullptr; }

}  // namespace

Result<SynthesisResult> synthesize(const Eigen::MatrixXd& coords,
                                   const std::vector<Motion>& samples, const BodyRoot& body_root,
                                   const Eigen::VectorXd& point, const SynthesisOptions& options,
                                   double outside_spacing) {
  if (options.clip_blend > 0)
    return Error{"blending clips needs the space's recipes (synthesize(const Space&, ...))"};
  SynthesisResult r;
  Status done = synthesize_at(coords, samples, body_root, point, options, outside_spacing,
                              no_cached_track, r);
  if (!done) return Error{done.error()};
  return r;
}

Status synthesize_into(const Space& space, const Eigen::VectorXd& point,
                       const SynthesisOptions& options, SynthesisResult& out) {
  auto cached = [&](int i) { return cached_root_track(space, i); };
  if (options.clip_blend <= 0) {
    Status done = synthesize_at(space.coords, space.samples, space.body(), point, options,
                                space.max_spacing, cached, out);
    // A space built to keep an effector's blended trajectory (effector_blend.h).
    if (done && space.effector.enabled())
      keep_space_effector(space, out.neighbors, out.weights, out.motion);
    return done;
  }
  // Over the clips (clip_blend.h): eq. (4) over the samples, expanded to the clips.
  SynthesisResult weighed;
  if (Status w =
          weigh_at(space.coords, space.samples.size(), point, options, space.max_spacing, weighed);
      !w)
    return w;
  weighed.clips =
      expanded_clip_weights(space, weighed.neighbors, weighed.weights, options.clip_blend);
  std::vector<int> clips;
  std::vector<double> clip_w;
  for (const ClipWeight& c : weighed.clips) {
    clips.push_back(c.clip);
    clip_w.push_back(c.weight);
  }
  weighed.motion = std::move(out.motion);  // its buffers are reused
  blend_neighbours(space.samples, space.body(), clips, clip_w, cached, weighed.motion);
  rest_pose_at_start(weighed.motion);
  if (space.effector.enabled()) keep_space_effector(space, clips, clip_w, weighed.motion);
  out = std::move(weighed);
  return ok_status();
}

Result<SynthesisResult> synthesize(const Space& space, const Eigen::VectorXd& point,
                                   const SynthesisOptions& options) {
  SynthesisResult r;
  Status done = synthesize_into(space, point, options, r);
  if (!done) return Error{done.error()};
  return r;
}

}  // namespace manimo
