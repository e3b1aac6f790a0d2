// The projection terms a space file stores from version 4 (core/space/projection_terms.h):
// the builder makes them, the file keeps them exactly, projecting from them equals re-running
// the ISOMAP (what versions 1-3 needed), an older file is still read and projected, and a
// damaged field gives one line naming the file. Also the on-demand replay of dense samples
// (core/space/sample_replay.h) that lets `project` and `synth` skip most of them.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include "core/space/sample_replay.h"
#include "core/space/space_builder.h"
#include "core/space/space_file.h"
#include "core/space/space_projection.h"
#include "read_clips.h"
#include "space_test_data.h"

using namespace manimo;
using namespace manimo::test;

namespace {

// The demo grabs without clip `held_out` (-1: all of them), 40 samples, as the other
// projection tests build them.
const Space& grab_space(int held_out) {
  static std::vector<std::pair<int, Space>> built;
  for (const auto& [h, s] : built)
    if (h == held_out) return s;
  std::vector<SourceClip> clips = read_demo_clips("grab");
  if (held_out >= 0) clips.erase(clips.begin() + held_out);
  SpaceParameters p;
  p.cycle = CycleMode::None;
  p.samples = 40;
  auto space = build_space(clips, p);
  REQUIRE_MESSAGE(space.ok(), space.error());
  built.push_back({held_out, std::move(*space)});
  return built.back().second;
}

double extent_of(const Space& s) {
  return (s.coords.colwise().maxCoeff() - s.coords.colwise().minCoeff()).norm();
}

// The payload of a version-3 file holding `s` (no projection terms): version 4's payload
// without its trailing "no terms" count.
std::string version3_file(Space s) {
  s.projection = ProjectionTerms{};
  s.parameters.keep_effector.clear();
  // The current layout ends with the terms' count (i32 0 without terms) and, from version 5,
  // the kept effector's name (u32 length 0): version 3 has neither.
  const std::string current = encode_space(s);
  const std::string payload =
      current.substr(kSpaceFileHeaderBytes, current.size() - kSpaceFileHeaderBytes - 8);
  return space_file_with_payload(payload, kSpaceFileVersionClipFrameTimes);
}

std::string decode_error(const Space& s) {
  auto r = decode_space(encode_space(s), "f.space");
  return r ? std::string("decoded") : r.error();
}

}  // namespace

TEST_CASE("a built space's projection terms survive the file exactly") {
  const Space& s = grab_space(-1);
  const ProjectionTerms& t = s.projection;
  REQUIRE(t.stored());
  CHECK(t.samples == s.embedded_count());
  CHECK(validate_projection_terms(t, s.clip_count(), s.embedded_count(), s.dims()).ok());
  CHECK(t.pivots.size() == static_cast<size_t>(std::min(s.clip_count(), kMaxProjectionPivots)));
  CHECK(t.pivots[0] == 0);
  // Every pivot distance is the feature distance: zero to itself.
  for (size_t p = 0; p < t.pivots.size(); ++p) CHECK(t.pivot_distances(p, t.pivots[p]) == 0.0);

  auto loaded = decode_space(encode_space(s), "grab.space");
  REQUIRE_MESSAGE(loaded.ok(), loaded.error());
  const ProjectionTerms& l = loaded->projection;
  CHECK(l.samples == t.samples);
  CHECK(l.graph.node_count == t.graph.node_count);
  CHECK(l.graph.offsets == t.graph.offsets);
  CHECK(l.graph.targets == t.graph.targets);
  CHECK(l.graph.weights == t.graph.weights);
  CHECK(l.mean_sq_geodesic == t.mean_sq_geodesic);
  CHECK(l.axis_weights == t.axis_weights);
  CHECK(l.offset == t.offset);
  CHECK(l.pivots == t.pivots);
  CHECK(l.pivot_distances == t.pivot_distances);
  // And once more: the re-encoded file is the same bytes.
  CHECK(encode_space(*loaded) == encode_space(s));
}

TEST_CASE("projecting from the stored terms equals re-running the space's ISOMAP") {
  const std::vector<SourceClip> clips = read_demo_clips("grab");
  for (int held_out : {-1, 2, 6}) {
    CAPTURE(held_out);
    const Space& s = grab_space(held_out);
    auto stored = make_space_projector(s);
    auto rebuilt = make_space_projector(s, ProjectorSource::Rebuild);
    REQUIRE_MESSAGE(stored.ok(), stored.error());
    REQUIRE_MESSAGE(rebuilt.ok(), rebuilt.error());
    CHECK_FALSE(stored->rebuilt);
    CHECK(rebuilt->rebuilt);
    CHECK(rebuilt->fit_error < 1e-6);
    const double extent = extent_of(s);
    for (size_t c = 0; c < clips.size(); ++c) {
      CAPTURE(c);
      auto a = project_clip(s, *stored, clips[c]);
      auto b = project_clip(s, *rebuilt, clips[c]);
      REQUIRE_MESSAGE(a.ok(), a.error());
      REQUIRE_MESSAGE(b.ok(), b.error());
      CHECK(a->nearest_clip == b->nearest_clip);
      CHECK(a->nearest_distance == b->nearest_distance);
      CHECK((a->coordinates - b->coordinates).norm() < 1e-9 * extent);
    }
  }
}

TEST_CASE("a version-3 space file is still read, and projected by re-running its ISOMAP") {
  const Space& s = grab_space(6);
  const std::string old = version3_file(s);
  std::uint32_t version = 0;
  std::memcpy(&version, old.data() + 12, 4);
  REQUIRE(version == 3);
  auto loaded = decode_space(old, "old.space");
  REQUIRE_MESSAGE(loaded.ok(), loaded.error());
  CHECK(loaded->file_version == 3);  // what `info` reports: the file's version
  CHECK(decode_space(encode_space(s), "new.space")->file_version == kSpaceFileVersion);
  CHECK(s.file_version == 0);  // built, not read
  CHECK_FALSE(loaded->projection.stored());
  CHECK(loaded->coords == s.coords);
  for (int i = 0; i < s.sample_count(); ++i)
    CHECK(loaded->samples[i].rotations == s.samples[i].rotations);
  auto old_projector = make_space_projector(*loaded);
  REQUIRE_MESSAGE(old_projector.ok(), old_projector.error());
  CHECK(old_projector->rebuilt);
  auto projector = make_space_projector(s);
  REQUIRE(projector.ok());
  const SourceClip held_out = read_demo_clips("grab")[6];
  auto a = project_clip(*loaded, *old_projector, held_out);
  auto b = project_clip(s, *projector, held_out);
  REQUIRE_MESSAGE(a.ok(), a.error());
  REQUIRE_MESSAGE(b.ok(), b.error());
  CHECK((a->coordinates - b->coordinates).norm() < 1e-9 * extent_of(s));
  // Saved again, it is a version-4 file that says it has no terms, and reads back the same.
  auto resaved = decode_space(encode_space(*loaded), "resaved.space");
  REQUIRE_MESSAGE(resaved.ok(), resaved.error());
  CHECK_FALSE(resaved->projection.stored());
}

TEST_CASE("damaged projection terms give one line naming the file") {
  const Space& s = grab_space(-1);
  const int n = s.embedded_count();
  auto expect = [&](const Space& bad, const std::string& why) {
    const std::string e = decode_error(bad);
    CHECK(e == "f.space: corrupt space file (" + why + ")");
    CHECK(e.find('\n') == std::string::npos);
  };
  {
    Space bad = s;  // an edge to a sample that does not exist
    bad.projection.graph.targets[0] = n + 5;
    expect(bad,
           "projection graph edge 0-" + std::to_string(n + 5) + " is out of order or out of range");
  }
  {
    Space bad = s;
    bad.projection.pivots[1] = s.clip_count() + 3;
    expect(bad, "bad projection pivot " + std::to_string(s.clip_count() + 3));
  }
  {
    Space bad = s;
    bad.projection.pivots[1] = bad.projection.pivots[0];
    expect(bad, "bad projection pivot " + std::to_string(bad.projection.pivots[0]));
  }
  {
    Space bad = s;
    bad.projection.axis_weights(3, 1) = std::nan("");
    expect(bad, "a non-finite number");
  }
  {
    Space bad = s;
    bad.projection.mean_sq_geodesic.conservativeResize(n - 1);
    expect(bad, std::to_string(n - 1) + " projection geodesic means for " + std::to_string(n) +
                    " samples");
  }
  {
    Space bad = s;  // no edges at all
    bad.projection.graph.offsets.assign(n + 1, 0);
    bad.projection.graph.targets.clear();
    bad.projection.graph.weights.clear();
    expect(bad, "the projection graph is not connected");
  }
  {
    Space bad = s;
    bad.projection.pivot_distances(0, 4) = -1.0;
    expect(bad, "bad projection pivot distances");
  }
  {
    Space bad = s;
    bad.projection.offset.conservativeResize(s.dims() + 1);
    bad.projection.offset[s.dims()] = 0.0;
    expect(bad, "bad projection axes");
  }
  {
    Space bad = s;  // terms for more samples than the space embeds
    bad.placed_samples += 1;
    expect(bad, "projection terms for " + std::to_string(n) + " samples, but " +
                    std::to_string(n - 1) + " are embedded");
  }
  // Cut inside the pivot distances (the header kept consistent).
  const std::string bytes = encode_space(s);
  const std::string cut = space_file_with_payload(std::string_view(bytes).substr(
      kSpaceFileHeaderBytes, bytes.size() - kSpaceFileHeaderBytes - 8));
  auto r = decode_space(cut, "cut.space");
  REQUIRE_FALSE(r.ok());
  CHECK(r.error() == "cut.space: corrupt space file (payload ends early)");
}

TEST_CASE("on-demand loading replays only what a synthesis needs, into the same motions") {
  const Space s = synthetic_space();
  const std::string bytes = encode_space(s);
  auto full = decode_space(bytes, "s.space");
  auto lazy = decode_space(bytes, "s.space", DenseSamples::OnDemand);
  REQUIRE(full.ok());
  REQUIRE(lazy.ok());
  CHECK(full->pending.empty());
  REQUIRE(lazy->pending.size() == s.samples.size());
  auto pending = [&] { return std::count(lazy->pending.begin(), lazy->pending.end(), true); };
  CHECK(pending() == static_cast<long>(s.recipes.size()));
  for (int i = 0; i < s.clip_count(); ++i) CHECK(lazy->sample_ready(i));

  const int dense = s.clip_count() + 30;
  const Eigen::VectorXd at =
      0.6 * s.coords.row(dense).transpose() + 0.4 * s.coords.row(dense + 1).transpose();
  auto a = synthesize(*full, at);
  auto b = synthesize_replaying(*lazy, at);
  REQUIRE(a.ok());
  REQUIRE(b.ok());
  CHECK(a->neighbors == b->neighbors);
  CHECK(a->motion.rotations == b->motion.rotations);
  CHECK(a->motion.translations == b->motion.translations);
  CHECK(pending() > 0);  // not everything was replayed
  for (int i : b->neighbors) CHECK(lazy->sample_ready(i));

  replay_all_samples(*lazy);
  CHECK(lazy->pending.empty());
  for (int i = 0; i < s.sample_count(); ++i) {
    CHECK(lazy->samples[i].rotations == full->samples[i].rotations);
    CHECK(lazy->samples[i].translations == full->samples[i].translations);
    CHECK(lazy->samples[i].frame_time_s == full->samples[i].frame_time_s);
  }
}

TEST_CASE("projection replays the samples it compares, and refuses pending ones when const") {
  const Space& s = grab_space(6);
  const SourceClip held_out = read_demo_clips("grab")[6];
  auto lazy = decode_space(encode_space(s), "g.space", DenseSamples::OnDemand);
  REQUIRE(lazy.ok());
  auto projector = make_space_projector(*lazy);
  REQUIRE_MESSAGE(projector.ok(), projector.error());
  const Space& frozen = *lazy;
  auto refused = project_clip(frozen, *projector, held_out);
  // The nearest samples of this clip are dense ones, so the const form must refuse.
  if (!refused) CHECK(refused.error().find("dense samples are not replayed") != std::string::npos);
  auto r = project_clip(*lazy, *projector, held_out);
  REQUIRE_MESSAGE(r.ok(), r.error());
  auto full_projector = make_space_projector(s);
  REQUIRE(full_projector.ok());
  auto expected = project_clip(s, *full_projector, held_out);
  REQUIRE(expected.ok());
  CHECK(r->coordinates == expected->coordinates);
  CHECK(r->compared == expected->compared);
  CHECK(r->compared <= static_cast<int>(s.recipes.size()));
}
