// Live re-embedding (core/space/live_reembed.h) on the demo walks (12 clips): the space's own
// parameters give the built space back, another k gives the ISOMAP of the same samples at
// that k, lambda and N re-filter the built samples with eq. (3), and what cannot be done
// live is one clear error line.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "core/embed/features.h"
#include "core/embed/isomap.h"
#include "core/space/live_reembed.h"
#include "core/space/resample.h"
#include "core/space/space_builder.h"
#include "procrustes.h"
#include "read_clips.h"

using namespace manimo;
using namespace manimo::test;

namespace {

SpaceParameters walk_parameters(int samples) {
  SpaceParameters p;
  p.samples = samples;
  p.time_limit_s = 60;  // never reached: the build is deterministic
  return p;
}

std::shared_ptr<const Space> built_walks(int samples) {
  auto s = build_space(read_demo_clips("walk"), walk_parameters(samples));
  REQUIRE_MESSAGE(s.ok(), s.error());
  return std::make_shared<const Space>(std::move(*s));
}

// One walk space of 300 samples for the whole file (a build takes about half a second).
const std::shared_ptr<const Space>& walks300() {
  static const std::shared_ptr<const Space> s = built_walks(300);
  return s;
}

LiveSpace prepared(const std::shared_ptr<const Space>& base) {
  auto live = prepare_live_space(base);
  REQUIRE_MESSAGE(live.ok(), live.error());
  return std::move(*live);
}

double max_abs_diff(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  REQUIRE(a.rows() == b.rows());
  REQUIRE(a.cols() == b.cols());
  return (a - b).cwiseAbs().maxCoeff();
}

}  // namespace

TEST_CASE("the space's own parameters give the built space back") {
  const auto& base = walks300();
  const LiveSpace live = prepared(base);
  CHECK(live.can_filter);
  CHECK(live.embedded == base->embedded_count());
  LiveStats stats;
  auto again = live_reembed(live, base->parameters, nullptr, &stats);
  REQUIRE_MESSAGE(again.ok(), again.error());
  CHECK(stats.kept == base->embedded_count() - base->clip_count());
  CHECK(again->sample_count() == base->sample_count());
  CHECK(again->placed_samples == base->placed_samples);
  CHECK(again->neighbors_used == base->neighbors_used);
  CHECK(again->notes == base->notes);
  CHECK(max_abs_diff(again->coords, base->coords) < 1e-9);
  CHECK(max_abs_diff(again->clip_coords, base->clip_coords) < 1e-12);
  for (size_t i = 0; i < base->recipes.size(); ++i) {
    CHECK(again->recipes[i].sources == base->recipes[i].sources);
    CHECK(again->recipes[i].weights == base->recipes[i].weights);
  }
  for (size_t i = 0; i < base->residual_variance.size(); ++i)
    CHECK(again->residual_variance[i] == doctest::Approx(base->residual_variance[i]).epsilon(1e-9));
  CHECK(again->projection.samples == base->projection.samples);
  CHECK(again->projection.pivots == base->projection.pivots);
  CHECK(max_abs_diff(again->projection.pivot_distances, base->projection.pivot_distances) < 1e-12);
}

TEST_CASE("a space without dense samples re-embedded at another k is build_space at that k") {
  const std::vector<SourceClip> clips = read_demo_clips("walk");
  auto base = build_space(clips, walk_parameters(0));
  REQUIRE_MESSAGE(base.ok(), base.error());
  const LiveSpace live = prepared(std::make_shared<const Space>(std::move(*base)));
  CHECK_FALSE(live.can_filter);
  SpaceParameters p = walk_parameters(0);
  p.neighbors = 6;
  auto full = build_space(clips, p);
  REQUIRE_MESSAGE(full.ok(), full.error());
  auto re = live_reembed(live, p);
  REQUIRE_MESSAGE(re.ok(), re.error());
  CHECK(re->neighbors_used == 6);
  CHECK(max_abs_diff(re->coords, full->coords) < 1e-9);
  CHECK(re->residual_variance.front() ==
        doctest::Approx(full->residual_variance.front()).epsilon(1e-9));
  // Only k can change here.
  p.lambda = 1.5;
  auto refused = live_reembed(live, p);
  REQUIRE_FALSE(refused.ok());
  CHECK(refused.error().find("no dense samples") != std::string::npos);
}

TEST_CASE("another k embeds the same samples as ISOMAP at that k from fresh distances") {
  const auto& base = walks300();
  const LiveSpace live = prepared(base);
  SpaceParameters p = base->parameters;
  p.neighbors = 8;
  auto re = live_reembed(live, p);
  REQUIRE_MESSAGE(re.ok(), re.error());
  CHECK(re->neighbors_used == 8);
  const int embedded = base->embedded_count();
  REQUIRE(re->embedded_count() == embedded);
  for (int i = base->clip_count(); i < embedded; ++i)
    CHECK(re->recipes[i - base->clip_count()].sources ==
          base->recipes[i - base->clip_count()].sources);
  // The independent path: features and distances of those samples computed again, ISOMAP
  // at k = 8; equal up to the rigid alignment onto the clips.
  std::vector<const Motion*> motions;
  for (int i = 0; i < embedded; ++i) motions.push_back(&base->samples[i]);
  const Eigen::MatrixXd d = pairwise_distances(feature_matrix(motions, space_feature_basis(*base)));
  IsomapOptions o;
  o.neighbors = 8;
  auto iso = isomap(d, o);
  REQUIRE_MESSAGE(iso.ok(), iso.error());
  CHECK(procrustes_error(iso->coords, re->coords.topRows(embedded)) < 1e-9);
  CHECK(re->notes.back().find("live re-embedding") == 0);
  // Against a full build at k = 8 (new samples, from the clips embedded at k = 8): the
  // clips' places in the two spaces, measured and bounded loosely.
  auto full = build_space(read_demo_clips("walk"), [&] {
    SpaceParameters f = walk_parameters(300);
    f.neighbors = 8;
    return f;
  }());
  REQUIRE_MESSAGE(full.ok(), full.error());
  const int n0 = base->clip_count();
  const double clip_error = procrustes_error(full->coords.topRows(n0), re->coords.topRows(n0));
  MESSAGE("k = 8: the clips' places, live against a full build: Procrustes error ", clip_error);
  CHECK(clip_error < 0.5);
}

TEST_CASE("lambda and N re-filter the built samples with eq. (3)") {
  const auto& base = walks300();
  const LiveSpace live = prepared(base);
  const int n0 = base->clip_count();
  const int made = base->embedded_count() - n0;
  SUBCASE("a smaller N keeps N of them, spread wider") {
    SpaceParameters p = base->parameters;
    p.samples = 150;
    LiveStats stats;
    auto re = live_reembed(live, p, nullptr, &stats);
    REQUIRE_MESSAGE(re.ok(), re.error());
    CHECK(stats.kept == 150 - n0);
    CHECK(stats.available == live.pool() - n0);
    CHECK(re->embedded_count() == 150);
    CHECK(re->parameters.samples == 150);
    CHECK(stats.threshold > live.built_threshold);
    // The kept samples are built ones (same recipe and motion as some base sample).
    const std::vector<int> kept = live_dense_selection(live, p.lambda, p.samples);
    REQUIRE(static_cast<int>(kept.size()) == stats.kept);
    for (size_t i = 0; i < kept.size(); ++i) {
      CHECK(re->recipes[i].sources == base->recipes[kept[i] - n0].sources);
      CHECK(re->recipes[i].weights == base->recipes[kept[i] - n0].weights);
    }
    // Spread wider where they were made than the built set.
    const int embedded = re->embedded_count();
    CHECK(mean_nearest_spacing(re->resample_coords.topRows(embedded)) >
          mean_nearest_spacing(base->resample_coords.topRows(base->embedded_count())));
  }
  SUBCASE("a larger lambda: the kept samples are at least its final tau apart") {
    double tau = 0;
    const std::vector<int> kept = live_dense_selection(live, 2.0, base->parameters.samples, &tau);
    CHECK(tau > 0);
    CHECK(static_cast<int>(kept.size()) == base->parameters.samples - n0);
    // Any two kept samples are at least the final tau, times the smaller of their shrink
    // factors, apart where they were made (each was checked against those kept before it at
    // a tau no smaller than the final one); each is that far from every clip too.
    for (size_t a = 0; a < kept.size(); ++a) {
      const double ra = live.spacing_scale[kept[a] - n0];
      for (int c = 0; c < n0; ++c)
        CHECK((live.made.row(kept[a]) - live.made.row(c)).norm() >= tau * ra * (1 - 1e-9));
      for (size_t b = 0; b < a; ++b) {
        const double r = std::min(ra, live.spacing_scale[kept[b] - n0]);
        CHECK((live.made.row(kept[a]) - live.made.row(kept[b])).norm() >= tau * r * (1 - 1e-9));
      }
    }
  }
  SUBCASE("a larger lambda at the built N takes extra samples for built ones too close") {
    SpaceParameters p = base->parameters;
    p.lambda = 1.5;
    LiveStats stats;
    auto re = live_reembed(live, p, nullptr, &stats);
    REQUIRE_MESSAGE(re.ok(), re.error());
    CHECK(stats.kept == made);
    const std::vector<int> kept = live_dense_selection(live, p.lambda, p.samples);
    const long extra =
        std::count_if(kept.begin(), kept.end(), [&](int i) { return i >= live.embedded; });
    MESSAGE("lambda 1.5: ", extra, " of ", kept.size(), " kept samples are extra ones");
    CHECK(extra > 0);
    // The extra samples are blends of the clips, as the built ones.
    for (int i : kept)
      if (i >= live.embedded)
        for (int src : live.extra_recipes[i - live.embedded].sources) CHECK(src < n0);
  }
  SUBCASE("a larger N grows into the extra samples; beyond the pool it keeps all, and says so") {
    CHECK(live.pool() - n0 > made);
    CHECK(live.pool() <= live_pool_target(n0, base->parameters.samples));
    SpaceParameters p = base->parameters;
    p.samples = 400;
    LiveStats stats;
    auto re = live_reembed(live, p, nullptr, &stats);
    REQUIRE_MESSAGE(re.ok(), re.error());
    CHECK(stats.kept == std::min(400 - n0, live.pool() - n0));
    p.samples = 2000;
    re = live_reembed(live, p, nullptr, &stats);
    REQUIRE_MESSAGE(re.ok(), re.error());
    CHECK(stats.kept == live.pool() - n0);
    CHECK(re->notes.back().find("no more were made") != std::string::npos);
  }
}

TEST_CASE("what cannot be done live is one clear line, and nothing is made") {
  const auto& base = walks300();
  const LiveSpace live = prepared(base);
  SpaceParameters p = base->parameters;
  SUBCASE("k too small: a disconnected graph is an error, not raised") {
    p.neighbors = 2;
    auto re = live_reembed(live, p);
    REQUIRE_FALSE(re.ok());
    CHECK(re.error().find("connected components; use a larger k") != std::string::npos);
    CHECK(re.error().find('\n') == std::string::npos);
  }
  SUBCASE("a tiny epsilon") {
    p.epsilon = 1e-6;
    auto re = live_reembed(live, p);
    REQUIRE_FALSE(re.ok());
    CHECK(re.error().find("epsilon graph") != std::string::npos);
  }
  SUBCASE("dims need a full build") {
    p.dims = 3;
    auto re = live_reembed(live, p);
    REQUIRE_FALSE(re.ok());
    CHECK(re.error() == "dims changes only with a full build (the space has 2, asked 3)");
  }
  SUBCASE("bad parameters") {
    p.lambda = 5;
    auto re = live_reembed(live, p);
    REQUIRE_FALSE(re.ok());
    CHECK(re.error().find("lambda must be between 0.5 and 3") == 0);
  }
  SUBCASE("cancelled") {
    std::atomic<bool> cancel{true};
    p.neighbors = 8;
    auto re = live_reembed(live, p, &cancel);
    REQUIRE_FALSE(re.ok());
    CHECK(re.error() == kCancelledError);
  }
  SUBCASE("a several-pass space re-embeds at another k but does not re-filter") {
    SpaceParameters two = walk_parameters(200);
    two.passes = 2;
    auto s = build_space(read_demo_clips("walk"), two);
    REQUIRE_MESSAGE(s.ok(), s.error());
    const LiveSpace multi = prepared(std::make_shared<const Space>(std::move(*s)));
    CHECK_FALSE(multi.can_filter);
    two.neighbors = 8;
    CHECK(live_reembed(multi, two).ok());
    two.lambda = 1.5;
    auto re = live_reembed(multi, two);
    REQUIRE_FALSE(re.ok());
    CHECK(re.error().find("one-pass space (this one has 2 passes)") != std::string::npos);
  }
  SUBCASE("a space with samples still pending") {
    Space pending = *base;
    pending.pending.assign(pending.sample_count(), false);
    pending.pending.back() = true;
    auto r = prepare_live_space(std::make_shared<const Space>(std::move(pending)));
    REQUIRE_FALSE(r.ok());
    CHECK(r.error() == "live re-embedding needs every sample replayed");
  }
}
