// The space pipeline (core/space/space_builder.h) on the demo grabs: what a built space
// holds and how it relates to its clips, reproducibility, progress, cancel and the
// parameter checks.
#include <doctest/doctest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <set>

#include "core/space/sample_replay.h"
#include "core/space/space_builder.h"
#include "core/space/space_coverage.h"
#include "core/space/space_file.h"
#include "read_clips.h"

using namespace manimo;
using namespace manimo::test;

namespace {
std::vector<SourceClip> demo_grab_clips() { return read_demo_clips("grab"); }
}  // namespace

TEST_CASE("builder: reproducible, reports progress, can be cancelled") {
  const auto clips = demo_grab_clips();
  SpaceParameters p;
  p.cycle = CycleMode::None;
  p.samples = 300;
  p.seed = 77;
  std::vector<double> fractions;
  auto a = build_space(clips, p, [&](double f, const std::string&) { fractions.push_back(f); });
  auto b = build_space(clips, p);
  REQUIRE_MESSAGE(a.ok(), a.error());
  REQUIRE(b.ok());
  // --samples counts the resampled set; placed samples fill holes after it (space_coverage.h).
  CHECK(a->sample_count() - a->placed_samples == 300);
  CHECK(space_coverage(*a).uncovered == 0);
  CHECK(a->coords == b->coords);
  CHECK(a->resample_coords == b->resample_coords);
  CHECK(std::is_sorted(fractions.begin(), fractions.end()));
  CHECK(fractions.back() == 1.0);
  // The first rows of the resampling-time coordinates are the clips-only ISOMAP.
  CHECK(a->resample_coords.topRows(9) == a->clip_coords);

  p.passes = 2;
  auto two = build_space(clips, p);
  REQUIRE(two.ok());
  CHECK(two->sample_count() - two->placed_samples == 300);
  CHECK(space_coverage(*two).uncovered == 0);

  std::atomic<bool> cancel{true};
  auto cancelled = build_space(clips, p, {}, &cancel);
  REQUIRE_FALSE(cancelled.ok());
  CHECK(cancelled.error() == "build cancelled");

  p.lambda = 3.5;
  CHECK(build_space(clips, p).error() == "lambda must be between 0.5 and 3 (got 3.5)");
}

TEST_CASE("a built space keeps its clips first, in order, and every sample is valid") {
  const auto clips = demo_grab_clips();
  REQUIRE(clips.size() == 9);
  SpaceParameters p;
  p.cycle = CycleMode::None;
  p.samples = 60;
  p.frames = 24;
  BuildStats stats;
  auto s = build_space(clips, p, {}, nullptr, &stats);
  REQUIRE_MESSAGE(s.ok(), s.error());
  CHECK(validate_space(*s).ok());
  CHECK(s->clip_count() == 9);
  CHECK(s->sample_count() - s->placed_samples == 60);
  CHECK(s->recipes.size() - s->placed_samples == 51u);
  CHECK(s->coords.rows() == s->sample_count());
  CHECK(s->coords.cols() == p.dims);
  CHECK(s->clip_coords.rows() == 9);
  CHECK(s->frames == 24);
  // Warped to L frames, the reference clip keeps its duration: L - 1 steps span its n - 1.
  const Motion& reference = clips[s->reference].motion;
  CHECK(s->frame_time_s ==
        doctest::Approx(reference.frame_time_s * (reference.frame_count - 1) / (p.frames - 1)));
  CHECK(skeleton_difference(s->skeleton, clips[0].motion.skeleton()) == "");
  for (int i = 0; i < 9; ++i) {
    CHECK(s->clips[i].name == clips[i].name);
    CHECK(s->clips[i].file == clips[i].file);
    CHECK(s->clips[i].source_frames == clips[i].motion.frame_count);
    CHECK(s->clips[i].warp.size() == 24u);
  }
  // Dense samples are blends of earlier samples and share a clip's skeleton, not a copy.
  std::set<const Skeleton*> clip_skeletons;
  for (int i = 0; i < 9; ++i) clip_skeletons.insert(s->samples[i].shared_skeleton().get());
  for (const Motion& m : s->samples) {
    CHECK(m.frame_count == 24);
    CHECK(clip_skeletons.count(m.shared_skeleton().get()) == 1);
  }
  for (size_t r = 0; r < s->recipes.size(); ++r) {
    const SampleRecipe& recipe = s->recipes[r];
    double sum = 0;
    for (size_t k = 0; k < recipe.sources.size(); ++k) {
      CHECK(recipe.sources[k] < 9 + static_cast<int>(r));
      CHECK(recipe.weights[k] > 0);
      sum += recipe.weights[k];
    }
    CHECK(sum == doctest::Approx(1.0));
  }
  CHECK(stats.preprocess_s >= 0);
  CHECK(stats.candidates > 0);
  CHECK(s->coords.allFinite());
}

TEST_CASE("the feature basis of a space weighs every joint and has unit reference rotations") {
  const auto clips = demo_grab_clips();
  SpaceParameters p;
  p.cycle = CycleMode::None;
  p.samples = 0;  // the clips alone
  auto s = build_space(clips, p);
  REQUIRE_MESSAGE(s.ok(), s.error());
  CHECK(s->sample_count() == 9);
  const FeatureBasis basis = space_feature_basis(*s);
  const int joints = s->skeleton.joint_count();
  REQUIRE(basis.weights.size() == static_cast<size_t>(joints));
  REQUIRE(basis.reference.size() == static_cast<size_t>(joints));
  for (int j = 0; j < joints; ++j) {
    CHECK(basis.weights[j] >= 0);
    CHECK(std::abs(basis.reference[j].norm() - 1.0) < 1e-12);
  }
  CHECK(basis.feature_size(s->frames) > 0);
}

TEST_CASE("bad parameters are refused in one line naming the parameter") {
  SpaceParameters ok;
  CHECK(validate_space_parameters(ok).ok());
  auto error = [](SpaceParameters p) {
    const Status s = validate_space_parameters(p);
    return s.ok() ? std::string("ok") : s.error();
  };
  SpaceParameters p = ok;
  p.dims = 0;
  CHECK(error(p) == "dims must be between 1 and 10 (got 0)");
  p = ok;
  p.neighbors = -1;
  CHECK(error(p) == "neighbors must be positive (got -1)");
  p = ok;
  p.neighbors = 5;
  p.epsilon = 0.5;
  CHECK(error(p) == "give either neighbors or epsilon, not both");
  p = ok;
  p.epsilon = std::nan("");
  CHECK(error(p) == "epsilon must be positive");
  p = ok;
  p.samples = -1;
  CHECK(error(p).rfind("samples must be between 0 and ", 0) == 0);
  p = ok;
  p.lambda = 0.25;
  CHECK(error(p) == "lambda must be between 0.5 and 3 (got 0.25)");
  p = ok;
  p.time_limit_s = -1;
  CHECK(error(p) == "time-limit must be a finite number of seconds, 0 or more (got -1)");
  p = ok;
  p.frames = 1;
  CHECK(error(p) == "frames must be between 2 and 10000 (got 1)");
  p = ok;
  p.passes = 0;
  CHECK(error(p) == "passes must be between 1 and 100");
}

TEST_CASE("too few clips is an error from preprocessing, not a crash") {
  auto clips = demo_grab_clips();
  clips.resize(2);
  SpaceParameters p;
  p.cycle = CycleMode::None;
  auto s = build_space(clips, p);
  REQUIRE_FALSE(s.ok());
  CHECK_FALSE(s.error().empty());
}

TEST_CASE("dense samples on demand: the same space and file, with the motions left pending") {
  const auto clips = demo_grab_clips();
  SpaceParameters p;
  p.cycle = CycleMode::None;
  p.samples = 300;
  p.seed = 5;
  for (int passes : {1, 2}) {
    CAPTURE(passes);
    p.passes = passes;
    auto made = build_space(clips, p);
    auto pending = build_space(clips, p, {}, nullptr, nullptr, DenseSamples::OnDemand);
    REQUIRE_MESSAGE(made.ok(), made.error());
    REQUIRE_MESSAGE(pending.ok(), pending.error());
    CHECK(made->pending.empty());
    REQUIRE(pending->pending.size() == static_cast<size_t>(pending->sample_count()));
    int left = 0;
    for (int i = 0; i < pending->sample_count(); ++i) left += !pending->sample_ready(i);
    // The holes' samples are made (from replayed sources); most dense samples never are.
    CHECK(left > (passes == 1 ? 200 : 100));
    for (int i = 0; i < pending->clip_count(); ++i) CHECK(pending->sample_ready(i));
    CHECK(encode_space(*pending) == encode_space(*made));
    replay_all_samples(*pending);
    REQUIRE(pending->sample_count() == made->sample_count());
    for (int i = 0; i < made->sample_count(); ++i) {
      CHECK(pending->samples[i].rotations == made->samples[i].rotations);
      CHECK(pending->samples[i].translations == made->samples[i].translations);
    }
  }
}
