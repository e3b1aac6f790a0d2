// `manimo eval`'s measurement (core/eval/evaluation.h) on the real Bandai walks (skipped when
// ../shared/data/bandai is absent): the 7 takes _005 held out of a space of the other 28.
#include <doctest/doctest.h>

#include <filesystem>

#include "core/bvh/bvh.h"
#include "core/eval/eval_chart.h"
#include "core/eval/eval_report.h"
#include "core/eval/evaluation.h"
#include "test_support.h"

using namespace manimo;

namespace {
std::vector<SourceClip> load(const std::vector<std::string>& files) {
  std::vector<SourceClip> clips;
  for (const std::string& f : files) {
    auto r = read_bvh(f);
    REQUIRE_MESSAGE(r.ok(), r.error());
    clips.push_back({std::filesystem::path(f).stem().string(), f, std::move(r->motion)});
  }
  return clips;
}
}  // namespace

TEST_CASE("held-out Bandai walks: smooth warps, own timing, synthesis against the baselines") {
  MANIMO_REQUIRE_BANDAI(dir);
  std::vector<std::string> train, hold;
  for (const std::string& f : test::bandai_files("_walk_"))
    (f.find("_005.bvh") != std::string::npos ? hold : train).push_back(f);
  REQUIRE(train.size() == 28);
  REQUIRE(hold.size() == 7);
  EvalOptions o;
  o.parameters.samples = 1000;
  auto report = evaluate(load(train), load(hold), o);
  REQUIRE_MESSAGE(report.ok(), report.error());
  const EvalTotals t = eval_totals(*report);
  MESSAGE(eval_summary_text(*report));
  CHECK(report->held_out.size() == 7);
  // Prepared clips: no frozen or skipped output frames, jitter near the raw data's.
  CHECK(t.frozen == 0);
  CHECK(t.skipped == 0);
  CHECK(t.rate_min >= 0.6);
  CHECK(t.rate_max <= 1.6);
  CHECK(t.prepared_jitter_ratio <= 1.2);
  CHECK(t.jitter_ratio <= 1.2);
  // Each clip keeps its timing: synthesis blends speed and cadence like the sources' raw ones.
  CHECK(t.speed_ratio_worst <= 0.03);
  CHECK(t.cadence_ratio_worst <= 0.03);
  for (const PreparedResult& p : report->prepared)
    CHECK(p.cadence_ratio == doctest::Approx(1).epsilon(0.01));
  // Style structure and held-out style.
  CHECK(report->style_matches == report->labelled_clips);
  CHECK(t.style_1nn == doctest::Approx(1.0));
  for (const HeldOutResult& h : report->held_out) {
    CHECK(std::isfinite(h.synthesis_error));
    CHECK(h.synthesis_error > 0);
    CHECK(std::isfinite(h.no_resampling_error));
  }
  const std::string folder = test::temp_dir("eval_chart");
  REQUIRE(write_error_chart(folder + "/chart.png", *report).ok());
  CHECK(std::filesystem::file_size(folder + "/chart.png") > 1000);
  const nlohmann::json j = eval_report_json(*report);
  CHECK(j["held_out"].size() == 7);
  CHECK(j["totals"]["frozen_steps"] == 0);
}

TEST_CASE("held-out Bandai walks with synthesis over the clips (--clip-blend)") {
  MANIMO_REQUIRE_BANDAI(dir);
  std::vector<std::string> train, hold;
  for (const std::string& f : test::bandai_files("_walk_"))
    (f.find("_005.bvh") != std::string::npos ? hold : train).push_back(f);
  EvalOptions o;
  o.parameters.samples = 1000;
  o.synthesis_neighbors = 32;
  o.clip_blend = 5;
  auto report = evaluate(load(train), load(hold), o);
  REQUIRE_MESSAGE(report.ok(), report.error());
  const EvalTotals t = eval_totals(*report);
  MESSAGE(eval_summary_text(*report));
  // The blend of at most 5 clips keeps each clip's timing like the paper's blend does.
  CHECK(t.speed_ratio_worst <= 0.03);
  CHECK(t.cadence_ratio_worst <= 0.03);
  CHECK(t.jitter_ratio <= 1.2);
  CHECK(t.synthesis_error < t.nearest_clip_error);
  for (const HeldOutResult& h : report->held_out) CHECK(std::isfinite(h.no_resampling_error));

  o.clip_blend = -1;
  auto bad = evaluate(load(train), load(hold), o);
  REQUIRE(!bad.ok());
  CHECK(bad.error() == "the clip blend count must be at least 0");
}
