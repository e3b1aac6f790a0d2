// Synthesis over the clips (core/space/clip_blend.h): recipe expansion against hand-made
// chains, the truncation rule and its continuity, and synthesis in the demo grab space.
#include <doctest/doctest.h>

#include <cmath>

#include "core/motion/motion_blend.h"
#include "core/space/clip_blend.h"
#include "core/space/space_builder.h"
#include "core/space/synthesis.h"
#include "read_clips.h"

using namespace manimo;
using namespace manimo::test;

namespace {

// Clips 0..2; sample 3 = (0 + 1) / 2; sample 4 = 0.5 * sample 3 + 0.5 * clip 2.
Space chain_space() {
  Space s;
  s.clips.resize(3);
  s.samples.resize(5);
  s.recipes.push_back({{0, 1}, {0.5, 0.5}});
  s.recipes.push_back({{3, 2}, {0.5, 0.5}});
  return s;
}

// Largest difference of any joint rotation (sign-aligned components) between two motions.
double rotation_gap(const Motion& a, const Motion& b) {
  double gap = 0.0;
  for (int f = 0; f < a.frame_count; ++f)
    for (int j = 0; j < a.joint_count(); ++j) {
      const Eigen::Vector4d qa = a.rotation(f, j).coeffs(), qb = b.rotation(f, j).coeffs();
      gap =
          std::max(gap, std::min((qa - qb).cwiseAbs().maxCoeff(), (qa + qb).cwiseAbs().maxCoeff()));
    }
  return gap;
}

}  // namespace

TEST_CASE("clip weights of a sample: its recipe chain pushed down to the clips") {
  const Space s = chain_space();
  CHECK(clip_weights_of_sample(s, 1) == std::vector<double>{0.0, 1.0, 0.0});
  const std::vector<double> w4 = clip_weights_of_sample(s, 4);
  REQUIRE(w4.size() == 3);
  CHECK(w4[0] == doctest::Approx(0.25));
  CHECK(w4[1] == doctest::Approx(0.25));
  CHECK(w4[2] == doctest::Approx(0.5));
}

TEST_CASE("expanded clip weights: sums over samples, then the kept ones minus the next") {
  const Space s = chain_space();
  // 0.5 x sample 4 + 0.5 x sample 3 = clips (0.375, 0.375, 0.25).
  auto all = expanded_clip_weights(s, {4, 3}, {0.5, 0.5}, 0);
  REQUIRE(all.size() == 3);
  CHECK(all[0].clip == 0);  // ties: lower clip first
  CHECK(all[0].weight == doctest::Approx(0.375));
  CHECK(all[1].clip == 1);
  CHECK(all[2].clip == 2);
  CHECK(all[2].weight == doctest::Approx(0.25));

  // Clips (0.5, 0.3, 0.2) by hand: sample 4 gives (0.25, 0.25, 0.5) ...
  auto two = expanded_clip_weights(s, {0, 1, 2}, {0.5, 0.3, 0.2}, 2);
  REQUIRE(two.size() == 2);
  CHECK(two[0].clip == 0);
  CHECK(two[0].weight == doctest::Approx(0.75));  // (0.5 - 0.2) / 0.4
  CHECK(two[1].clip == 1);
  CHECK(two[1].weight == doctest::Approx(0.25));  // (0.3 - 0.2) / 0.4

  // Kept clips tied with the next: they share equally rather than divide by zero.
  auto tied = expanded_clip_weights(s, {0, 1, 2}, {1.0 / 3, 1.0 / 3, 1.0 / 3}, 2);
  REQUIRE(tied.size() == 2);
  CHECK(tied[0].weight == doctest::Approx(0.5));
  CHECK(tied[1].weight == doctest::Approx(0.5));
  CHECK(expanded_clip_weights(s, {}, {}, 2).empty());
}

TEST_CASE("truncation is continuous: a clip leaves the kept set at weight 0") {
  const Space s = chain_space();
  for (double e : {1e-9, -1e-9}) {
    auto w = expanded_clip_weights(s, {0, 1, 2}, {0.4, 0.3 + e, 0.3 - e}, 2);
    REQUIRE(w.size() >= 1);
    CHECK(w[0].clip == 0);
    CHECK(w[0].weight == doctest::Approx(1.0).epsilon(1e-6));  // the swapping clip: about 0
  }
}

TEST_CASE("demo grabs: synthesis over the clips reproduces clips, reports its blend, is smooth") {
  const auto clips = read_demo_clips("grab");
  REQUIRE(clips.size() == 9);
  SpaceParameters p;
  p.cycle = CycleMode::None;
  p.samples = 600;
  auto s = build_space(clips, p);
  REQUIRE_MESSAGE(s.ok(), s.error());
  SynthesisOptions wide;
  wide.neighbors = 32;
  wide.clip_blend = 5;

  // On a clip: that clip, alone.
  const Eigen::VectorXd on_clip = s->coords.row(4).transpose();
  auto at_clip = synthesize(*s, on_clip, wide);
  REQUIRE(at_clip.ok());
  REQUIRE(at_clip->clips.size() == 1);
  CHECK(at_clip->clips[0].clip == 4);
  CHECK(rotation_gap(at_clip->motion, s->samples[4]) < 1e-12);

  // Between samples: at most 5 clips, weights descending and summing to 1, and the motion
  // is blend_motions of exactly those clips.
  const Eigen::VectorXd mid = s->coords.colwise().mean().transpose();
  auto between = synthesize(*s, mid, wide);
  REQUIRE(between.ok());
  REQUIRE(!between->clips.empty());
  CHECK(between->clips.size() <= 5);
  double sum = 0.0;
  std::vector<const Motion*> used;
  std::vector<double> used_w;
  for (size_t i = 0; i < between->clips.size(); ++i) {
    sum += between->clips[i].weight;
    if (i > 0) CHECK(between->clips[i].weight <= between->clips[i - 1].weight);
    used.push_back(&s->samples[between->clips[i].clip]);
    used_w.push_back(between->clips[i].weight);
  }
  CHECK(sum == doctest::Approx(1.0));
  Motion expected;
  blend_motions(used, used_w, s->body(), expected);
  CHECK(rotation_gap(between->motion, expected) < 1e-12);
  CHECK(between->neighbors.size() == 32);  // the samples eq. (4) weighed

  // Along a line across the space, consecutive syntheses differ little: no jump when a
  // clip enters or leaves the kept set (compared with the paper's blend of samples).
  const Eigen::VectorXd lo = s->coords.colwise().minCoeff().transpose();
  const Eigen::VectorXd hi = s->coords.colwise().maxCoeff().transpose();
  double worst_clip = 0.0, worst_paper = 0.0;
  Motion prev_clip, prev_paper;
  for (int i = 0; i <= 400; ++i) {
    const Eigen::VectorXd q = lo + (hi - lo) * (i / 400.0);
    auto c = synthesize(*s, q, wide);
    auto pa = synthesize(*s, q, SynthesisOptions{});
    REQUIRE(c.ok());
    REQUIRE(pa.ok());
    if (i > 0) {
      worst_clip = std::max(worst_clip, rotation_gap(c->motion, prev_clip));
      worst_paper = std::max(worst_paper, rotation_gap(pa->motion, prev_paper));
    }
    prev_clip = std::move(c->motion);
    prev_paper = std::move(pa->motion);
  }
  MESSAGE("largest step along the diagonal: clips " << worst_clip << ", samples " << worst_paper);
  CHECK(worst_clip <= std::max(2.0 * worst_paper, 1e-3));
}

TEST_CASE("clip blend: errors name the cause") {
  const auto clips = read_demo_clips("grab");
  SpaceParameters p;
  p.cycle = CycleMode::None;
  p.samples = 0;
  auto s = build_space(clips, p);
  REQUIRE_MESSAGE(s.ok(), s.error());
  SynthesisOptions bad;
  bad.clip_blend = -1;
  auto r = synthesize(*s, Eigen::Vector2d(0, 0), bad);
  REQUIRE(!r.ok());
  CHECK(r.error() == "the clip blend count must be at least 0 (got -1)");
  SynthesisOptions no_recipes;
  no_recipes.clip_blend = 3;
  auto low = synthesize(s->coords, s->samples, s->body(), Eigen::Vector2d(0, 0), no_recipes);
  REQUIRE(!low.ok());
  CHECK(low.error().find("recipes") != std::string::npos);
  // A space of clips only: the clips' own eq. (4) weights, truncated.
  auto bare = synthesize(*s, s->coords.colwise().mean().transpose(), no_recipes);
  REQUIRE(bare.ok());
  CHECK(bare->clips.size() <= 3);
}
