// Coverage of a 2-D space (core/space/space_coverage.h): holes in the clips' hull are found,
// filled with placed samples (synthesis recipes) without raising the outside threshold, and
// the placed samples survive the space file.
#include <doctest/doctest.h>

#include <algorithm>

#include "core/space/space_builder.h"
#include "core/space/space_coverage.h"
#include "core/space/space_file.h"
#include "core/space/synthesis.h"
#include "read_clips.h"

using namespace manimo;
using namespace manimo::test;

namespace {
// The grab clips without resampling: 9 samples, far apart.
Space clips_only() {
  SpaceParameters p;
  p.cycle = CycleMode::None;
  p.samples = 0;
  auto built = build_space(read_demo_clips("grab"), p);
  REQUIRE_MESSAGE(built.ok(), built.error());
  return std::move(*built);
}
}  // namespace

TEST_CASE("holes are filled with placed samples within the threshold; the file keeps them") {
  Space s = clips_only();
  // A threshold a quarter of the clips' spacing leaves most of the hull uncovered.
  const double threshold = 0.25 * max_nearest_spacing(s.coords);
  s.max_spacing = threshold;
  const Coverage before = space_coverage(s, 100);
  REQUIRE(before.grid_points > 0);
  REQUIRE(before.uncovered > before.grid_points / 2);
  const int samples = s.sample_count();
  const int added = fill_coverage_holes(s, 4, 100);
  CHECK(added > 0);
  CHECK(s.placed_samples == added);
  CHECK(s.sample_count() == samples + added);
  CHECK(validate_space(s).ok());
  Space at_threshold = s;
  at_threshold.max_spacing = threshold;
  CHECK(space_coverage(at_threshold, 100).uncovered == 0);
  CHECK(s.max_spacing == max_nearest_spacing(s.coords));
  // Each placed sample lies within the threshold of an earlier sample.
  for (int i = samples; i < s.sample_count(); ++i) {
    double nearest = 1e300;
    for (int j = 0; j < i; ++j)
      nearest = std::min(nearest, (s.coords.row(i) - s.coords.row(j)).norm());
    CHECK(nearest <= threshold * (1 + 1e-9));
  }
  // A placed sample is the synthesis at its point.
  const int last = s.sample_count() - 1;
  auto synth = synthesize(s.coords.topRows(last), {s.samples.begin(), s.samples.begin() + last},
                          s.body(), s.coords.row(last).transpose(), SynthesisOptions{});
  REQUIRE(synth.ok());
  for (size_t k = 0; k < s.samples[last].rotations.size(); ++k)
    CHECK((s.samples[last].rotations[k].coeffs() - synth->motion.rotations[k].coeffs()).norm() <
          1e-12);

  auto back = decode_space(encode_space(s), "filled.space");
  REQUIRE_MESSAGE(back.ok(), back.error());
  CHECK(back->placed_samples == s.placed_samples);
  CHECK(back->sample_count() == s.sample_count());
  CHECK(back->coords == s.coords);
  for (size_t k = 0; k < s.samples[last].rotations.size(); ++k)
    CHECK(back->samples[last].rotations[k].coeffs() == s.samples[last].rotations[k].coeffs());
}

TEST_CASE("a space that is not 2-D is neither measured nor filled") {
  Space s = clips_only();
  s.max_spacing = 0.25 * max_nearest_spacing(s.coords);
  Space one = s;
  one.coords = s.coords.leftCols(1);
  CHECK(space_coverage(one).grid_points == 0);
  CHECK(fill_coverage_holes(one) == 0);
  CHECK(one.placed_samples == 0);
}
