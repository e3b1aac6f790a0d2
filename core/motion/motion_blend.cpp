#include "core/motion/motion_blend.h"

#include <cassert>
#include <cmath>

#include "core/motion/root_motion.h"

namespace manimo {
namespace {
int largest_weight(const double* w, int n) {
  int ref = 0;
  for (int i = 1; i < n; ++i)
    if (w[i] > w[ref]) ref = i;
  return ref;
}

// The sign-aligned weighted sum of quaternion coefficients, aligned to the reference r
// (the source with the largest weight): c(i) is the i-th source's coefficients.
template <class CoeffsAt>
Eigen::Vector4d aligned_sum(const CoeffsAt& c, const double* w, int n, const Eigen::Vector4d& r) {
  Eigen::Vector4d sum = Eigen::Vector4d::Zero();
  for (int i = 0; i < n; ++i) {
    if (w[i] == 0.0) continue;
    const Eigen::Vector4d ci = c(i);
    // w or -w by a multiplication with exactly 1 or -1, not a branch: which sign a source
    // gets varies from joint to joint, and mispredicted branches were much of the blend.
    sum += (w[i] * (1.0 - 2.0 * static_cast<double>(ci.dot(r) < 0.0))) * ci;
  }
  return sum;
}

// average_quaternions with the reference (largest weight) chosen by the caller: q(i) is the
// i-th quaternion.
template <class QuatAt>
Eigen::Quaterniond average_aligned_to(const QuatAt& q, const double* w, int n, int ref) {
  Eigen::Vector4d sum = aligned_sum([&](int i) { return q(i).coeffs(); }, w, n, q(ref).coeffs());
  const double norm = sum.norm();
  if (!(norm > 1e-12)) return q(ref);
  sum /= norm;
  return Eigen::Quaterniond(sum.w(), sum.x(), sum.y(), sum.z());
}

// The blended rotation and translation of every (frame, joint) element, straight from the
// sources' arrays in storage order; the weights and so the reference source are the same
// for all. Two passes: the sums, then the norms of all of them at once, so that the square
// roots (much of a blend when done one element at a time) run as Eigen's packet operations,
// two elements per instruction. The same operations as average_aligned_to per element, so
// the same bits (the demo spaces are reproduced byte for byte).
void blend_elements(const std::vector<const Motion*>& motions, const double* w, int ref,
                    Motion& out) {
  const int k = static_cast<int>(motions.size());
  const Eigen::Index elements = static_cast<Eigen::Index>(out.rotations.size());
  using Coeffs = Eigen::Map<const Eigen::Matrix4Xd>;  // a quaternion array as 4 x n (x y z w)
  using Points = Eigen::Map<const Eigen::Matrix3Xd>;
  std::vector<Coeffs> rotations;
  std::vector<Points> translations;
  for (int i = 0; i < k; ++i) {
    rotations.emplace_back(motions[i]->rotations.data()->coeffs().data(), 4, elements);
    translations.emplace_back(motions[i]->translations.data()->data(), 3, elements);
  }
  Eigen::Map<Eigen::Matrix4Xd> out_rotations(out.rotations.data()->coeffs().data(), 4, elements);
  Eigen::Map<Eigen::Matrix3Xd> out_translations(out.translations.data()->data(), 3, elements);
  Eigen::ArrayXd norm(elements);  // the squared norms first
  for (Eigen::Index e = 0; e < elements; ++e) {
    Eigen::Vector3d t = Eigen::Vector3d::Zero();
    for (int i = 0; i < k; ++i) t += w[i] * translations[i].col(e);
    out_translations.col(e) = t;
    const Eigen::Vector4d sum =
        aligned_sum([&](int i) { return rotations[i].col(e); }, w, k, rotations[ref].col(e));
    out_rotations.col(e) = sum;
    norm[e] = sum.squaredNorm();
  }
  norm = norm.sqrt();
  for (Eigen::Index e = 0; e < elements; ++e) {
    if (norm[e] > 1e-12)
      out_rotations.col(e) /= norm[e];
    else
      out_rotations.col(e) = rotations[ref].col(e);
  }
}
}  // namespace

Eigen::Quaterniond average_quaternions(const Eigen::Quaterniond* q, const double* w, int n) {
  return average_aligned_to([q](int i) -> const Eigen::Quaterniond& { return q[i]; }, w, n,
                            largest_weight(w, n));
}

void blend_motions(const std::vector<const Motion*>& motions, const std::vector<double>& weights,
                   const BodyRoot& body, Motion& out) {
  blend_motions(motions, weights, body, out, {});
}

void blend_motions(const std::vector<const Motion*>& motions, const std::vector<double>& weights_in,
                   const BodyRoot& body, Motion& out,
                   const std::vector<const RootMotion*>& given_tracks) {
  assert(!motions.empty() && motions.size() == weights_in.size());
  const int k = static_cast<int>(motions.size());
  const Motion& first = *motions[0];
  double total = 0.0;
  for (double w : weights_in) total += w;
  assert(total > 0.0);
  std::vector<double> w(k);
  for (int i = 0; i < k; ++i) w[i] = weights_in[i] / total;
  for (int i = 0; i < k; ++i) {
    assert(motions[i]->frame_count == first.frame_count);
    assert(motions[i]->joint_count() == first.joint_count());
    if (w[i] == 1.0) {  // exact copy: synthesis on a sample returns that sample
      if (&out != motions[i]) out = *motions[i];
      return;
    }
  }
  const int frames = first.frame_count, joints = first.joint_count();
  out.set_skeleton(first.shared_skeleton());
  // Eq. (5) applied to time: the blend lasts the weighted mean of its sources' durations.
  out.frame_time_s = 0.0;
  for (int i = 0; i < k; ++i) out.frame_time_s += w[i] * motions[i]->frame_time_s;
  out.frame_count = frames;
  out.rotations.resize(static_cast<size_t>(frames) * joints);
  out.translations.resize(static_cast<size_t>(frames) * joints);

  const int ref = largest_weight(w.data(), k);
  blend_elements(motions, w.data(), ref, out);

  // The body root: blend its track in the body frame, then integrate.
  std::vector<RootMotion> own(given_tracks.empty() ? k : 0);
  std::vector<const RootMotion*> track_of = given_tracks;
  if (given_tracks.empty())
    for (int i = 0; i < k; ++i) {
      own[i] = root_motion_of(*motions[i], body.joint, body.forward_local);
      track_of.push_back(&own[i]);
    }
  assert(static_cast<int>(track_of.size()) == k);
  auto tracks = [&](int i) -> const RootMotion& { return *track_of[i]; };
  RootMotion blended;
  blended.step_xz.assign(frames, Eigen::Vector2d::Zero());
  blended.turn_rad.assign(frames, 0.0);
  blended.height.assign(frames, 0.0);
  blended.tilt.resize(frames);
  // Start heading: circular mean, so headings near +-pi do not average to 0.
  double s = 0.0, c = 0.0;
  for (int i = 0; i < k; ++i) {
    s += w[i] * std::sin(tracks(i).start_heading_rad);
    c += w[i] * std::cos(tracks(i).start_heading_rad);
    blended.start_xz += w[i] * tracks(i).start_xz;
  }
  blended.start_heading_rad =
      (s * s + c * c > 1e-24) ? std::atan2(s, c) : tracks(0).start_heading_rad;
  for (int f = 0; f < frames; ++f) {
    for (int i = 0; i < k; ++i) {
      blended.step_xz[f] += w[i] * tracks(i).step_xz[f];
      blended.turn_rad[f] += w[i] * tracks(i).turn_rad[f];
      blended.height[f] += w[i] * tracks(i).height[f];
    }
    blended.tilt[f] = average_aligned_to(
        [&](int i) -> const Eigen::Quaterniond& { return tracks(i).tilt[f]; }, w.data(), k, ref);
  }
  integrate_root_motion(blended, body.joint, out);
}

Motion blend_motions(const std::vector<const Motion*>& motions, const std::vector<double>& weights,
                     const BodyRoot& body) {
  Motion out;
  blend_motions(motions, weights, body, out);
  return out;
}

}  // namespace manimo
