// Preprocessing on the committed demo library (assets/demo): the walks' known cycle lengths
// and heel-strike phase (from their JSON sidecars), and one-shot grabs and step-overs.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/bvh/bvh.h"
#include "core/prep/preprocess.h"
#include "read_clips.h"
#include "test_support.h"

using namespace manimo;
namespace fs = std::filesystem;

namespace {
std::vector<SourceClip> load_group(const std::string& group) {
  return test::read_demo_clips(group);
}

nlohmann::json sidecar(const std::string& bvh_path) {
  std::ifstream in(fs::path(bvh_path).replace_extension(".json"));
  return nlohmann::json::parse(in);
}
}  // namespace

TEST_CASE("demo walks: periods match the generator's cycle lengths, cycles start at one phase") {
  const std::vector<SourceClip> clips = load_group("walk");
  REQUIRE(clips.size() == 12);
  const auto r = preprocess(clips, {});
  REQUIRE_MESSAGE(r.ok(), r.error());
  CHECK(r->cyclic);
  double first_phase = -1;
  for (size_t i = 0; i < clips.size(); ++i) {
    const PreparedClip& c = r->clips[i];
    CAPTURE(c.name);
    const nlohmann::json meta = sidecar(clips[i].file);
    const double cycle_s = meta["cycle_s"];
    CHECK(c.cut_cycle);
    // Periods are not whole frames (0.926 s = 55.6 frames at 60 fps): found to 1 %.
    CHECK(c.period_s == doctest::Approx(cycle_s).epsilon(0.01));
    const double cycle_frames = cycle_s / clips[i].motion.frame_time_s;
    CHECK(std::abs(c.cycle_end - c.cycle_begin - cycle_frames) <= 1.0);
    // The generator's left heel strikes at t = 0, so the phase of cycle_begin in the gait
    // (fraction of a cycle) must be the same for every clip, whatever its period.
    const double phase = std::fmod(c.cycle_begin / cycle_frames, 1.0);
    if (first_phase < 0) first_phase = phase;
    const double diff = std::abs(std::remainder(phase - first_phase, 1.0));
    CHECK(diff * cycle_frames <= 1.5);  // within about a frame
    CHECK(c.motion.frame_count == r->frames);
  }
}

TEST_CASE("demo grabs and step-overs are one-shot: Auto keeps them whole") {
  for (const std::string group : {"grab", "step_over"}) {
    CAPTURE(group);
    const std::vector<SourceClip> clips = load_group(group);
    REQUIRE(clips.size() == 9);
    const auto r = preprocess(clips, {});
    REQUIRE_MESSAGE(r.ok(), r.error());
    CHECK_FALSE(r->cyclic);
    for (size_t i = 0; i < clips.size(); ++i) {
      CHECK_FALSE(r->clips[i].cut_cycle);
      CHECK(r->clips[i].cycle_begin == 0);
      CHECK(r->clips[i].cycle_end == clips[i].motion.frame_count);
      CHECK(r->clips[i].warp.back() == doctest::Approx(clips[i].motion.frame_count - 1));
    }
  }
}
