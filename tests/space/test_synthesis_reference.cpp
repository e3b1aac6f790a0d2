// synthesize() against a straightforward implementation of the paper's eq. (4) and (5) written
// here from their definitions: every sample's distance sorted, the weights, and per frame and
// joint a plain loop over the sources, the body root blended from root_motion_of() of each
// source (its definition). The fast path (cached root tracks, reused buffers, fused loops)
// must give the same motions to 1e-12 at many random points, on spaces made every way a
// space is made: built, loaded (all samples or on demand), re-embedded live, hand-made.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <random>

#include "core/motion/root_motion.h"
#include "core/space/live_reembed.h"
#include "core/space/sample_replay.h"
#include "core/space/space_builder.h"
#include "core/space/space_file.h"
#include "core/space/synthesis.h"
#include "read_clips.h"
#include "synthetic_motion.h"
#include "test_support.h"

using namespace manimo;
using namespace manimo::test;

namespace {

struct Reference {
  std::vector<int> neighbors;
  std::vector<double> weights;
  Motion motion;
};

Eigen::Quaterniond aligned_average(const std::vector<Eigen::Quaterniond>& q,
                                   const std::vector<double>& w, size_t ref) {
  Eigen::Vector4d sum = Eigen::Vector4d::Zero();
  for (size_t i = 0; i < q.size(); ++i)
    sum += (q[i].coeffs().dot(q[ref].coeffs()) < 0 ? -w[i] : w[i]) * q[i].coeffs();
  if (!(sum.norm() > 1e-12)) return q[ref];
  sum.normalize();
  return Eigen::Quaterniond(sum.w(), sum.x(), sum.y(), sum.z());
}

Reference reference_synthesis(const Space& s, const Eigen::VectorXd& p, int k) {
  const int n = s.sample_count();
  std::vector<std::pair<double, int>> by_distance;
  // Ordered by squared distance (ties: lower index), as nearest_samples() promises.
  for (int i = 0; i < n; ++i)
    by_distance.push_back({(s.coords.row(i).transpose() - p).squaredNorm(), i});
  std::sort(by_distance.begin(), by_distance.end());
  k = std::min(k, n);
  Reference r;
  std::vector<double> d;
  for (int i = 0; i < k; ++i) {
    r.neighbors.push_back(by_distance[i].second);
    d.push_back(std::sqrt(by_distance[i].first));
  }
  r.weights.assign(k, 0.0);
  if (d[0] == 0.0) {
    r.weights[0] = 1.0;
  } else {
    double total = 0;
    for (int i = 0; i < k; ++i) total += r.weights[i] = std::max(0.0, 1 / d[i] - 1 / d[k - 1]);
    for (double& w : r.weights) w = total > 0 ? w / total : 1.0 / k;
  }
  std::vector<const Motion*> src;
  std::vector<double> w;
  for (int i = 0; i < k; ++i)
    if (r.weights[i] > 0) src.push_back(&s.samples[r.neighbors[i]]), w.push_back(r.weights[i]);
  const size_t ref = std::max_element(w.begin(), w.end()) - w.begin();

  Motion& m = r.motion;
  m = *src[0];
  if (src.size() > 1) {
    m.frame_time_s = 0;
    for (size_t i = 0; i < src.size(); ++i) m.frame_time_s += w[i] * src[i]->frame_time_s;
    for (int f = 0; f < m.frame_count; ++f)
      for (int j = 0; j < m.joint_count(); ++j) {
        std::vector<Eigen::Quaterniond> q;
        Eigen::Vector3d t = Eigen::Vector3d::Zero();
        for (size_t i = 0; i < src.size(); ++i) {
          q.push_back(src[i]->rotation(f, j));
          t += w[i] * src[i]->translation(f, j);
        }
        m.rotation(f, j) = aligned_average(q, w, ref);
        m.translation(f, j) = t;
      }
    std::vector<RootMotion> tracks;
    for (const Motion* sm : src)
      tracks.push_back(root_motion_of(*sm, s.body_root, s.body_forward_local));
    RootMotion b = tracks[0];
    double sin_sum = 0, cos_sum = 0;
    b.start_xz.setZero();
    for (size_t i = 0; i < src.size(); ++i) {
      sin_sum += w[i] * std::sin(tracks[i].start_heading_rad);
      cos_sum += w[i] * std::cos(tracks[i].start_heading_rad);
      b.start_xz += w[i] * tracks[i].start_xz;
    }
    if (sin_sum * sin_sum + cos_sum * cos_sum > 1e-24)
      b.start_heading_rad = std::atan2(sin_sum, cos_sum);
    for (int f = 0; f < m.frame_count; ++f) {
      b.step_xz[f].setZero();
      b.turn_rad[f] = b.height[f] = 0;
      std::vector<Eigen::Quaterniond> tilt;
      for (size_t i = 0; i < src.size(); ++i) {
        b.step_xz[f] += w[i] * tracks[i].step_xz[f];
        b.turn_rad[f] += w[i] * tracks[i].turn_rad[f];
        b.height[f] += w[i] * tracks[i].height[f];
        tilt.push_back(tracks[i].tilt[f]);
      }
      b.tilt[f] = aligned_average(tilt, w, ref);
    }
    integrate_root_motion(b, s.body_root, m);
  }
  Skeleton skeleton = m.skeleton();
  for (int j = 0; j < m.joint_count(); ++j)
    if (skeleton.joints[j].has_position_channels()) skeleton.joints[j].offset = m.translation(0, j);
  m.set_skeleton(std::move(skeleton));
  return r;
}

// Largest difference between the fast and the reference result, relative to each value's
// size for translations (centimetres, up to metres away from the origin).
double difference(const SynthesisResult& a, const Reference& b) {
  double worst = 0;
  auto at = [&](double x, double y) {
    worst = std::max(worst, std::abs(x - y) / std::max(1.0, std::abs(y)));
  };
  if (a.neighbors != b.neighbors)
    for (size_t i = 0; i < std::min(a.neighbors.size(), b.neighbors.size()); ++i)
      MESSAGE(i << ": " << a.neighbors[i] << " " << b.neighbors[i]);
  REQUIRE(a.neighbors == b.neighbors);
  REQUIRE(a.weights.size() == b.weights.size());
  for (size_t i = 0; i < a.weights.size(); ++i) at(a.weights[i], b.weights[i]);
  const Motion &m = a.motion, &r = b.motion;
  REQUIRE(m.frame_count == r.frame_count);
  REQUIRE(m.rotations.size() == r.rotations.size());
  REQUIRE(m.translations.size() == r.translations.size());
  at(m.frame_time_s, r.frame_time_s);
  for (size_t e = 0; e < m.rotations.size(); ++e)
    for (int c = 0; c < 4; ++c) at(m.rotations[e].coeffs()[c], r.rotations[e].coeffs()[c]);
  for (size_t e = 0; e < m.translations.size(); ++e)
    for (int c = 0; c < 3; ++c) at(m.translations[e][c], r.translations[e][c]);
  REQUIRE(skeleton_difference(m.skeleton(), r.skeleton()) == "");
  for (int j = 0; j < m.joint_count(); ++j)
    for (int c = 0; c < 3; ++c)
      at(m.skeleton().joints[j].offset[c], r.skeleton().joints[j].offset[c]);
  return worst;
}

// Random points in the coordinates' bounding box (as the benchmark), near samples and on them,
// with several k; `synth` is the fast path under test.
template <class Synth>
void compare_at_random_points(const Space& s, int points, const Synth& synth) {
  const Eigen::VectorXd lo = s.coords.colwise().minCoeff(), hi = s.coords.colwise().maxCoeff();
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::uniform_int_distribution<int> pick(0, s.sample_count() - 1);
  double worst = 0;
  for (int t = 0; t < points; ++t) {
    Eigen::VectorXd p(s.dims());
    for (int c = 0; c < p.size(); ++c) p[c] = lo[c] + unit(rng) * (hi[c] - lo[c]);
    if (t % 5 == 3) p = s.coords.row(pick(rng)).transpose();
    if (t % 5 == 4)
      p = s.coords.row(pick(rng)).transpose() +
          0.3 * s.max_spacing * Eigen::VectorXd::Random(s.dims());
    const int k = 1 + t % 6;
    SynthesisOptions o;
    o.neighbors = k;
    auto fast = synth(p, o);
    REQUIRE_MESSAGE(fast.ok(), fast.error());
    worst = std::max(worst, difference(*fast, reference_synthesis(s, p, k)));
  }
  MESSAGE("largest relative difference from the reference at " << points << " points: " << worst);
  CHECK(worst < 1e-12);
}

void compare_at_random_points(const Space& s, int points) {
  compare_at_random_points(s, points, [&](const Eigen::VectorXd& p, const SynthesisOptions& o) {
    return synthesize(s, p, o);
  });
}

Space demo_built(const std::string& group, int samples) {
  SpaceParameters p;
  p.cycle = group == "walk" ? CycleMode::Auto : CycleMode::None;
  p.samples = samples;
  auto s = build_space(read_demo_clips(group), p);
  REQUIRE_MESSAGE(s.ok(), s.error());
  return std::move(*s);
}

}  // namespace

TEST_CASE("synthesis equals the reference on a hand-made space (no cached tracks)") {
  Space s;
  s.frames = 30;
  s.body_root = 1;
  s.coords.resize(9, 2);
  for (int i = 0; i < 9; ++i) {
    const int x = i % 3, y = i / 3;
    s.coords.row(i) << x, y;
    s.samples.push_back(chain_motion(30, 0.1 * x, 1.0 + 0.5 * y, 0.2 + 0.2 * x, 0.1 * y));
  }
  s.skeleton = s.samples[0].skeleton();
  s.max_spacing = max_nearest_spacing(s.coords);
  compare_at_random_points(s, 300);
}

TEST_CASE("synthesis equals the reference on built demo spaces, grabs and walks") {
  compare_at_random_points(demo_built("grab", 300), 400);
  compare_at_random_points(demo_built("walk", 300), 400);
}

TEST_CASE("synthesis equals the reference on loaded spaces, replayed and on demand") {
  const std::string path = temp_dir("synthesis_reference") + "/grab.space";
  const Space built = demo_built("grab", 200);
  REQUIRE(save_space(path, built).ok());
  auto all = load_space(path, DenseSamples::Replay);
  REQUIRE_MESSAGE(all.ok(), all.error());
  compare_at_random_points(*all, 300);
  auto lazy = load_space(path, DenseSamples::OnDemand);
  REQUIRE_MESSAGE(lazy.ok(), lazy.error());
  Space& on_demand = *lazy;
  compare_at_random_points(*all, 300, [&](const Eigen::VectorXd& p, const SynthesisOptions& o) {
    return synthesize_replaying(on_demand, p, o);
  });
}

TEST_CASE("synthesis equals the reference on a live re-embedding at another k and N") {
  auto base = std::make_shared<const Space>(demo_built("walk", 200));
  auto live = prepare_live_space(base);
  REQUIRE_MESSAGE(live.ok(), live.error());
  SpaceParameters p = base->parameters;
  p.neighbors = 9;
  p.samples = 260;
  auto re = live_reembed(*live, p);
  REQUIRE_MESSAGE(re.ok(), re.error());
  compare_at_random_points(*re, 300);
}

TEST_CASE("Bandai walks: synthesis equals the reference") {
  MANIMO_REQUIRE_BANDAI(dir);
  SpaceParameters p;
  p.samples = 600;
  auto s = build_space(read_clips(bandai_files("_walk_")), p);
  REQUIRE_MESSAGE(s.ok(), s.error());
  compare_at_random_points(*s, 300);
}

TEST_CASE("synthesize_into reuses one result across calls and equals the reference") {
  const Space s = demo_built("grab", 200);
  SynthesisResult kept;
  compare_at_random_points(s, 300, [&](const Eigen::VectorXd& p, const SynthesisOptions& o) {
    Status done = synthesize_into(s, p, o, kept);
    return done ? Result<SynthesisResult>(kept) : Result<SynthesisResult>(Error{done.error()});
  });
  // An error leaves the result as it was.
  const std::vector<int> before = kept.neighbors;
  const Status bad = synthesize_into(s, Eigen::Vector3d(0, 0, 0), {}, kept);
  CHECK_FALSE(bad.ok());
  CHECK(kept.neighbors == before);
}
