// `manimo eval` on the command line: usage errors are one line with exit code 1; a run on
// three synthetic walks writes the JSON report and the PNG chart.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/bvh/bvh.h"
#include "synthetic_gait.h"
#include "test_support.h"

using namespace manimo;

TEST_CASE("manimo eval needs something to hold out and names a missing file") {
  const std::string folder = test::temp_dir("eval_cli_errors");
  test::GaitParams p;
  const std::string a = folder + "/a.bvh";
  REQUIRE(write_bvh(a, test::make_gait(p)).ok());
  test::RunResult r = test::run_manimo("eval " + a);
  CHECK(r.exit_code == 1);
  CHECK(r.err.find("--holdout") != std::string::npos);
  r = test::run_manimo("eval " + a + " --holdout " + folder + "/missing.bvh");
  CHECK(r.exit_code == 1);
  CHECK(r.err.find("missing.bvh") != std::string::npos);
  r = test::run_manimo("eval " + a + " --leave-one-out --synth-neighbors 0");
  CHECK(r.exit_code == 1);
  CHECK(r.err.find("--synth-neighbors") != std::string::npos);
  // The resampling options reach the builds it makes, with build's checks.
  r = test::run_manimo("eval " + a + " --leave-one-out --lambda 0");
  CHECK(r.exit_code == 1);
  CHECK(r.err.find("lambda must be between 0.5 and 3 (got 0)") != std::string::npos);
  r = test::run_manimo("eval " + a + " --leave-one-out --passes 0");
  CHECK(r.exit_code == 1);
  CHECK(r.err.find("passes must be between 1 and 100") != std::string::npos);
}

TEST_CASE("manimo eval on synthetic walks writes a report and a chart") {
  const std::string folder = test::temp_dir("eval_cli_run");
  std::string clips;
  for (int i = 0; i < 5; ++i) {
    test::GaitParams p;
    p.swing_rad = 0.35 + 0.05 * i;
    p.period_frames = 30 + i;
    p.speed_per_frame = 3.5 + 0.2 * i;
    const std::string f = folder + "/walk_" + std::to_string(i) + ".bvh";
    REQUIRE(write_bvh(f, test::make_gait(p)).ok());
    clips += " " + f;
  }
  const std::string report = folder + "/r.json", chart = folder + "/c.png";
  const test::RunResult r =
      test::run_manimo("eval" + clips + " --leave-one-out --samples 40 --json --report " + report +
                       " --chart " + chart);
  REQUIRE_MESSAGE(r.exit_code == 0, r.err);
  const nlohmann::json out = nlohmann::json::parse(r.out);
  CHECK(out["held_out"].size() == 5);
  CHECK(out["totals"]["frozen_steps"] == 0);
  std::ifstream in(report);
  CHECK(nlohmann::json::parse(in)["clips"] == 5);
  CHECK(std::filesystem::file_size(chart) > 1000);
}
