#include "core/space/space.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <limits>

#include "core/embed/nearest_neighbors.h"
#include "core/motion/frame_time.h"
#include "core/motion/motion_blend.h"
#include "core/space/space_limits.h"

namespace manimo {

Status validate_space_size(std::uint64_t samples, int frames, int joints) {
  if (samples > static_cast<std::uint64_t>(kMaxSpaceSamples))
    return Error{std::to_string(samples) + " samples; a space holds at most " +
                 std::to_string(kMaxSpaceSamples)};
  // One frame of one joint in memory: a quaternion and a translation. With samples <= 20000
  // and frames <= kMaxSpaceFrames (callers check), the product stays far below 2^64.
  const std::uint64_t per_joint_frame = sizeof(Eigen::Quaterniond) + sizeof(Eigen::Vector3d);
  const std::uint64_t bytes = samples * static_cast<std::uint64_t>(std::max(frames, 0)) *
                              static_cast<std::uint64_t>(std::max(joints, 0)) * per_joint_frame;
  if (bytes <= kMaxSpaceMotionBytes) return ok_status();
  char why[200];
  std::snprintf(why, sizeof why,
                "%llu samples x %d frames x %d joints of motion take %.0f MiB; a space holds at "
                "most %llu MiB",
                static_cast<unsigned long long>(samples), frames, joints,
                static_cast<double>(bytes) / (1 << 20),
                static_cast<unsigned long long>(kMaxSpaceMotionBytes >> 20));
  return Error{why};
}

Status validate_space(const Space& s) {
  const size_t n0 = s.clips.size();
  const size_t n = n0 + s.recipes.size();
  if (n0 == 0) return Error{"the space has no clips"};
  if (s.frames < 1) return Error{"the space has no frames"};
  if (!(s.frame_time_s >= kMinFrameTimeS && s.frame_time_s <= kMaxFrameTimeS))
    return Error{"bad frame time"};
  if (s.skeleton.joint_count() == 0) return Error{"the space has no skeleton"};
  if (s.body_root < 0 || s.body_root >= s.skeleton.joint_count())
    return Error{"bad body root joint index"};
  if (!(std::abs(s.body_forward_local.norm() - 1.0) < 1e-6)) return Error{"bad body forward axis"};
  if (s.reference < 0 || static_cast<size_t>(s.reference) >= n0)
    return Error{"bad reference clip index"};
  if (s.samples.size() != n) return Error{"sample count does not match clips + recipes"};
  if (static_cast<size_t>(s.coords.rows()) != n)
    return Error{"coordinate rows do not match the sample count"};
  if (s.coords.cols() < 1 || s.coords.cols() > 16) return Error{"bad dimension count"};
  if (!s.coords.allFinite() || !s.clip_coords.allFinite() || !s.resample_coords.allFinite())
    return Error{"non-finite coordinates"};
  for (size_t i = 0; i < s.recipes.size(); ++i) {
    const SampleRecipe& r = s.recipes[i];
    if (r.sources.empty() || r.sources.size() != r.weights.size()) return Error{"malformed recipe"};
    double sum = 0.0;
    for (size_t k = 0; k < r.sources.size(); ++k) {
      if (r.sources[k] < 0 || static_cast<size_t>(r.sources[k]) >= n0 + i)
        return Error{"recipe of sample " + std::to_string(n0 + i) + " refers to a later sample"};
      if (!(r.weights[k] >= 0.0) || !std::isfinite(r.weights[k])) return Error{"bad recipe weight"};
      sum += r.weights[k];
    }
    if (!(std::abs(sum - 1.0) < 1e-6)) return Error{"recipe weights do not sum to 1"};
  }
  const int joints = s.skeleton.joint_count();
  for (size_t i = 0; i < n0; ++i) {
    const Motion& m = s.samples[i];
    if (m.frame_count != s.frames || m.joint_count() != joints ||
        m.rotations.size() != static_cast<size_t>(s.frames) * joints ||
        m.translations.size() != m.rotations.size())
      return Error{"clip " + std::to_string(i) + " has the wrong size"};
    for (const auto& q : m.rotations)
      if (!std::isfinite(q.squaredNorm()) || std::abs(q.norm() - 1.0) > 1e-6)
        return Error{"clip " + std::to_string(i) + " has a non-unit rotation"};
    for (const auto& t : m.translations)
      if (!t.allFinite())
        return Error{"clip " + std::to_string(i) + " has a non-finite translation"};
  }
  return ok_status();
}

double max_nearest_spacing(const Eigen::MatrixXd& coords) {
  const std::vector<double> d = nearest_neighbor_distances(coords);
  return d.empty() ? 0.0 : *std::max_element(d.begin(), d.end());
}

std::vector<std::string> labels_from_names(const std::vector<std::string>& names) {
  std::vector<std::string> stems;
  for (std::string s : names) {
    size_t end = s.size();
    while (end > 0 && std::isdigit(static_cast<unsigned char>(s[end - 1]))) --end;
    if (end < s.size() && end > 0 && (s[end - 1] == '_' || s[end - 1] == '-')) s.resize(end - 1);
    stems.push_back(s);
  }
  if (stems.size() < 2) return stems;
  // Longest common prefix, cut back to a separator so words stay whole.
  size_t common = stems[0].size();
  for (const std::string& s : stems) {
    size_t k = 0;
    while (k < common && k < s.size() && s[k] == stems[0][k]) ++k;
    common = k;
  }
  while (common > 0 && stems[0][common - 1] != '_' && stems[0][common - 1] != '-') --common;
  for (std::string& s : stems)
    if (common < s.size()) s = s.substr(common);
  return stems;
}

}  // namespace manimo
