// Refining a projected point (core/control/projection_refine.h): synthesis at the refined
// point is never farther from the clip than at the ISOMAP point, a clip of the space stays on
// its own point, held-out clips get measurably nearer, and bad input is refused by name.
#include <doctest/doctest.h>

#include "core/control/projection_refine.h"
#include "core/space/space_builder.h"
#include "core/space/space_projection.h"
#include "read_clips.h"

using namespace manimo;

namespace {

struct Built {
  Space space;
  SpaceProjector projector;
};

// The demo grabs without `left_out` (an index; -1 keeps all), a small dense set.
Built grab_space(int left_out) {
  std::vector<SourceClip> clips = test::read_demo_clips("grab");
  if (left_out >= 0) clips.erase(clips.begin() + left_out);
  SpaceParameters p;
  p.cycle = CycleMode::None;
  p.samples = 120;
  auto space = build_space(clips, p);
  REQUIRE_MESSAGE(space, space.error());
  auto projector = make_space_projector(*space);
  REQUIRE_MESSAGE(projector, projector.error());
  return {std::move(*space), std::move(*projector)};
}

}  // namespace

TEST_CASE("a clip of the space is refined onto its own point: synthesis there is the clip") {
  Built b = grab_space(-1);
  const std::vector<SourceClip> clips = test::read_demo_clips("grab");
  auto p = project_clip(b.space, b.projector, clips[2]);
  REQUIRE_MESSAGE(p, p.error());
  auto r = refine_projected_point(b.space, b.projector.basis, p->feature, p->coordinates);
  REQUIRE_MESSAGE(r, r.error());
  CHECK(r->distance_before < 1e-9);
  CHECK(r->distance_after == r->distance_before);
  CHECK((r->coordinates - p->coordinates).norm() < 1e-9);
}

TEST_CASE("held-out clips: refined syntheses are nearer the clip than at the ISOMAP point") {
  const std::vector<SourceClip> clips = test::read_demo_clips("grab");
  double before = 0, after = 0;
  int evaluations = 0;
  for (int out : {1, 4, 7}) {  // middle clips of the 3 x 3 grid: inside the others' hull
    CAPTURE(out);
    Built b = grab_space(out);
    auto p = project_clip(b.space, b.projector, clips[out]);
    REQUIRE_MESSAGE(p, p.error());
    auto r = refine_projected_point(b.space, b.projector.basis, p->feature, p->coordinates);
    REQUIRE_MESSAGE(r, r.error());
    CHECK(r->distance_after <= r->distance_before);
    CHECK(r->evaluations <= 200);
    // What it reports is what synthesis at the point gives.
    auto s = synthesize(b.space, r->coordinates);
    REQUIRE(s);
    CHECK((motion_feature(s->motion, b.projector.basis) - p->feature).norm() ==
          doctest::Approx(r->distance_after).epsilon(1e-9));
    // Inside the samples' bounding box.
    for (int c = 0; c < b.space.dims(); ++c) {
      CHECK(r->coordinates[c] >= b.space.coords.col(c).minCoeff());
      CHECK(r->coordinates[c] <= b.space.coords.col(c).maxCoeff());
    }
    before += r->distance_before, after += r->distance_after;
    evaluations += r->evaluations;
  }
  MESSAGE("held-out grabs, feature distance of synthesis to the clip: "
          << before / 3 << " at the ISOMAP point, " << after / 3 << " refined (" << evaluations / 3
          << " syntheses each)");
  CHECK(after < 0.98 * before);  // 0.965 measured (2026-12-25)
}

TEST_CASE("refine_projected_point refuses a point of the wrong dimension and pending samples") {
  Built b = grab_space(-1);
  const Eigen::VectorXd feature = b.projector.clip_features.row(0).transpose();
  auto wrong =
      refine_projected_point(b.space, b.projector.basis, feature, Eigen::VectorXd::Zero(3));
  CHECK(wrong.error() == "the point has 3 coordinates but the space has 2 dimensions");
  const Space& pending = [&]() -> const Space& {
    b.space.pending.assign(b.space.sample_count(), false);
    b.space.pending[b.space.sample_count() - 1] = true;
    return b.space;
  }();
  auto refused = refine_projected_point(pending, b.projector.basis, feature,
                                        pending.coords.row(0).transpose());
  CHECK(refused.error() == "refining a projection needs the space's samples made (1 pending)");
}
