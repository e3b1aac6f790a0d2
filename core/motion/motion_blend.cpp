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
// (the source with the largest weight): c(i) is the i-th source's coefficients. K > 0: n is
// K, known at compile time, so the loop unrolls (a blend of 3 or 4 samples ran at half the
// speed with the count a run-time value).
template <int K = 0, class CoeffsAt>
Eigen::Vector4d aligned_sum(const CoeffsAt& c, const double* w, int n, const Eigen::Vector4d& r) {
  Eigen::Vector4d sum = Eigen::Vector4d::Zero();
  for (int i = 0; i < (K > 0 ? K : n); ++i) {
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
  sum *= 1.0 / norm;  // as blend_elements does: the same bits
  return Eigen::Quaterniond(sum.w(), sum.x(), sum.y(), sum.z());
}

// The blended rotation and translation of every (frame, joint) element, straight from the
// sources' arrays in storage order; the weights and so the reference source are the same
// for all. Two passes: the sums, then the norms of all of them at once, so that the square
// roots (much of a blend when done one element at a time) run as Eigen's packet operations,
// two elements per instruction. The same operations as average_aligned_to per element, so
// the same bits (the demo spaces are reproduced byte for byte). rotation[i] (4 coefficients
// x y z w per element) and translation[i] (3) are the i-th source's, w[i] its nonzero weight
// (a zero weight adds nothing, to the bit); K as aligned_sum's.
constexpr Eigen::Index kAhead = 24;  // elements prefetched ahead of the sums

template <int K>
void blend_elements(const double* const* rotation, const double* const* translation,
                    const double* w, int count, int ref, Motion& out) {
  const int k = K > 0 ? K : count;
  const Eigen::Index elements = static_cast<Eigen::Index>(out.rotations.size());
  using Coeffs = Eigen::Map<const Eigen::Vector4d>;
  using Point = Eigen::Map<const Eigen::Vector3d>;
  double* const rotations = out.rotations.data()->coeffs().data();
  double* const translations = out.translations.data()->data();
  Eigen::ArrayXd norm(elements);  // the squared norms first
  for (Eigen::Index e = 0; e < elements; ++e) {
    // The sources are rarely in cache (a click picks samples anywhere in the space): ask for
    // them a few hundred bytes ahead of the sums, as the hardware alone did not.
    if (e % 2 == 0)
      for (int i = 0; i < k; ++i) {
        __builtin_prefetch(rotation[i] + 4 * (e + kAhead));
        if (e % 4 == 0) __builtin_prefetch(translation[i] + 3 * (e + kAhead));
      }
    Eigen::Vector3d t = Eigen::Vector3d::Zero();
    for (int i = 0; i < k; ++i) t += w[i] * Point(translation[i] + 3 * e);
    Eigen::Map<Eigen::Vector3d>(translations + 3 * e) = t;
    const Eigen::Vector4d sum = aligned_sum<K>([&](int i) { return Coeffs(rotation[i] + 4 * e); },
                                               w, k, Coeffs(rotation[ref] + 4 * e));
    Eigen::Map<Eigen::Vector4d>(rotations + 4 * e) = sum;
    norm[e] = sum.squaredNorm();
  }
  norm = norm.sqrt();
  // One reciprocal per element, two elements per instruction, then multiplications:
  // dividing each coefficient was a third of the blend.
  const Eigen::ArrayXd inverse = norm.inverse();
  for (Eigen::Index e = 0; e < elements; ++e) {
    Eigen::Map<Eigen::Vector4d> q(rotations + 4 * e);
    if (norm[e] > 1e-12)
      q *= inverse[e];
    else
      q = Coeffs(rotation[ref] + 4 * e);
  }
}

void blend_elements(const std::vector<const Motion*>& motions, const double* w, int ref,
                    Motion& out) {
  std::vector<const double*> rotation, translation;
  std::vector<double> weight;
  int used_ref = 0;
  for (size_t i = 0; i < motions.size(); ++i) {
    if (w[i] == 0.0) continue;
    if (static_cast<int>(i) == ref) used_ref = static_cast<int>(weight.size());
    rotation.push_back(motions[i]->rotations.data()->coeffs().data());
    translation.push_back(motions[i]->translations.data()->data());
    weight.push_back(w[i]);
  }
  const int n = static_cast<int>(weight.size());
  const double* const* r = rotation.data();
  const double* const* t = translation.data();
  switch (n) {
    case 2:
      return blend_elements<2>(r, t, weight.data(), n, used_ref, out);
    case 3:
      return blend_elements<3>(r, t, weight.data(), n, used_ref, out);
    case 4:
      return blend_elements<4>(r, t, weight.data(), n, used_ref, out);
    case 5:
      return blend_elements<5>(r, t, weight.data(), n, used_ref, out);
    default:
      return blend_elements<0>(r, t, weight.data(), n, used_ref, out);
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
