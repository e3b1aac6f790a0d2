// blend_motions (eq. 5) against a plain reference: the per-frame, per-joint loop it was
// before it was made faster, written out here with its own quaternion average. The result
// must not move by more than 1e-12 on the demo grab and walk spaces' samples and on
// synthetic clips with opposite-sign quaternions and zero weights.
#include <doctest/doctest.h>

#include <algorithm>
#include <random>

#include "core/motion/motion_blend.h"
#include "core/motion/root_motion.h"
#include "core/space/space_builder.h"
#include "core/space/synthesis.h"
#include "read_clips.h"
#include "synthetic_motion.h"

using namespace manimo;
using namespace manimo::test;

namespace {

Eigen::Quaterniond reference_average(const std::vector<Eigen::Quaterniond>& q,
                                     const std::vector<double>& w) {
  int ref = 0;
  for (size_t i = 1; i < q.size(); ++i)
    if (w[i] > w[ref]) ref = int(i);
  Eigen::Vector4d sum = Eigen::Vector4d::Zero();
  for (size_t i = 0; i < q.size(); ++i) {
    if (w[i] == 0.0) continue;
    const double sign = q[i].coeffs().dot(q[ref].coeffs()) < 0.0 ? -1.0 : 1.0;
    sum += sign * w[i] * q[i].coeffs();
  }
  if (!(sum.norm() > 1e-12)) return q[ref];
  sum.normalize();
  return Eigen::Quaterniond(sum.w(), sum.x(), sum.y(), sum.z());
}

Motion reference_blend(const std::vector<const Motion*>& motions, std::vector<double> w,
                       const BodyRoot& body) {
  const int k = int(motions.size());
  double total = 0.0;
  for (double x : w) total += x;
  for (double& x : w) x /= total;
  for (int i = 0; i < k; ++i)
    if (w[i] == 1.0) return *motions[i];
  const Motion& first = *motions[0];
  Motion out;
  out.set_skeleton(first.shared_skeleton());
  out.frame_time_s = 0.0;
  for (int i = 0; i < k; ++i) out.frame_time_s += w[i] * motions[i]->frame_time_s;
  out.frame_count = first.frame_count;
  out.rotations.resize(first.rotations.size());
  out.translations.resize(first.translations.size());
  std::vector<Eigen::Quaterniond> q(k);
  for (int f = 0; f < first.frame_count; ++f)
    for (int j = 0; j < first.joint_count(); ++j) {
      Eigen::Vector3d t = Eigen::Vector3d::Zero();
      for (int i = 0; i < k; ++i) {
        q[i] = motions[i]->rotation(f, j);
        t += w[i] * motions[i]->translation(f, j);
      }
      out.rotation(f, j) = reference_average(q, w);
      out.translation(f, j) = t;
    }
  std::vector<RootMotion> tracks;
  for (const Motion* m : motions)
    tracks.push_back(root_motion_of(*m, body.joint, body.forward_local));
  RootMotion b;
  const int n = first.frame_count;
  b.step_xz.assign(n, Eigen::Vector2d::Zero());
  b.turn_rad.assign(n, 0.0);
  b.height.assign(n, 0.0);
  b.tilt.resize(n);
  double s = 0.0, c = 0.0;
  for (int i = 0; i < k; ++i) {
    s += w[i] * std::sin(tracks[i].start_heading_rad);
    c += w[i] * std::cos(tracks[i].start_heading_rad);
    b.start_xz += w[i] * tracks[i].start_xz;
  }
  b.start_heading_rad = (s * s + c * c > 1e-24) ? std::atan2(s, c) : tracks[0].start_heading_rad;
  for (int f = 0; f < n; ++f) {
    for (int i = 0; i < k; ++i) {
      b.step_xz[f] += w[i] * tracks[i].step_xz[f];
      b.turn_rad[f] += w[i] * tracks[i].turn_rad[f];
      b.height[f] += w[i] * tracks[i].height[f];
      q[i] = tracks[i].tilt[f];
    }
    b.tilt[f] = reference_average(q, w);
  }
  integrate_root_motion(b, body.joint, out);
  return out;
}

// Largest coefficient difference between two motions of one layout (1e30 if they differ in it).
double max_difference(const Motion& a, const Motion& b) {
  if (a.rotations.size() != b.rotations.size() || a.translations.size() != b.translations.size())
    return 1e30;
  double d = std::abs(a.frame_time_s - b.frame_time_s);
  for (size_t e = 0; e < a.rotations.size(); ++e) {
    d = std::max(d, (a.rotations[e].coeffs() - b.rotations[e].coeffs()).cwiseAbs().maxCoeff());
    d = std::max(d, (a.translations[e] - b.translations[e]).cwiseAbs().maxCoeff());
  }
  return d;
}

// Random blends of 1..5 of the space's samples, some weights zero, against the reference.
void check_random_blends(const Space& space, int trials, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> pick(0, space.sample_count() - 1), count(1, 5);
  std::uniform_real_distribution<double> weight(0.0, 1.0);
  double worst = 0.0;
  Motion out;  // reused, as synthesis and replay reuse theirs
  for (int t = 0; t < trials; ++t) {
    std::vector<const Motion*> ms;
    std::vector<double> w;
    const int k = count(rng);
    for (int i = 0; i < k; ++i) {
      ms.push_back(&space.samples[pick(rng)]);
      w.push_back(i > 0 && weight(rng) < 0.2 ? 0.0 : weight(rng) + 1e-3);
    }
    blend_motions(ms, w, space.body(), out);
    worst = std::max(worst, max_difference(out, reference_blend(ms, w, space.body())));
  }
  MESSAGE("largest difference from the reference blend: " << worst);
  CHECK(worst <= 1e-12);
}

Space demo_space(const std::string& group) {
  SpaceParameters p;
  p.cycle = group == "walk" ? CycleMode::Auto : CycleMode::None;
  p.samples = 300;
  Result<Space> s = build_space(read_demo_clips(group), p);
  REQUIRE_MESSAGE(s.ok(), s.error());
  return std::move(*s);
}

}  // namespace

TEST_CASE("blend_motions matches the plain reference blend on synthetic clips") {
  const Motion a = chain_motion(25, 0.0, 2.0, 0.3, 0.0);
  Motion b = chain_motion(25, 2.5, 1.5, 0.6, 0.4);
  for (size_t e = 0; e < b.rotations.size(); e += 3)
    b.rotations[e].coeffs() *= -1.0;  // same rotations
  const Motion c = chain_motion(25, -1.0, 1.0, 0.1, 0.8);
  const std::vector<std::vector<double>> weights = {
      {0.5, 0.5, 0.0}, {0.2, 0.3, 0.5}, {0.0, 1.0, 2.0}, {3.0, 1e-9, 1.0}};
  for (const auto& w : weights) {
    const Motion m = blend_motions({&a, &b, &c}, w, 1);
    CHECK(max_difference(m, reference_blend({&a, &b, &c}, w, 1)) <= 1e-12);
  }
  // A weight of 1 after normalisation copies that motion.
  CHECK(max_difference(blend_motions({&a, &b}, {0.0, 2.0}, 1), b) == 0.0);
}

TEST_CASE("blend_motions matches the plain reference blend on the demo spaces' samples") {
  for (const char* group : {"grab", "walk"}) {
    CAPTURE(group);
    check_random_blends(demo_space(group), 60, 11);
  }
}

TEST_CASE("synthesis in the demo grab space matches the reference blend of its neighbours") {
  const Space space = demo_space("grab");
  std::mt19937 rng(5);
  const Eigen::VectorXd lo = space.coords.colwise().minCoeff(),
                        hi = space.coords.colwise().maxCoeff();
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  double worst = 0.0;
  for (int t = 0; t < 40; ++t) {
    Eigen::VectorXd p(space.dims());
    for (int c = 0; c < p.size(); ++c) p[c] = lo[c] + unit(rng) * (hi[c] - lo[c]);
    auto r = synthesize(space, p);
    REQUIRE(r.ok());
    std::vector<const Motion*> used;
    std::vector<double> w;
    for (size_t i = 0; i < r->neighbors.size(); ++i)
      if (r->weights[i] > 0.0)
        used.push_back(&space.samples[r->neighbors[i]]), w.push_back(r->weights[i]);
    worst = std::max(worst, max_difference(r->motion, reference_blend(used, w, space.body())));
  }
  MESSAGE("largest difference from the reference: " << worst);
  CHECK(worst <= 1e-12);
}
