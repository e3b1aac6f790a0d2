// The space commands as other tools call them: build, synth, project, info; every bad
// input gives one line on stderr and exit code 1.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/base/atomic_file.h"
#include "core/bvh/bvh.h"
#include "core/space/space_file.h"
#include "test_support.h"

using namespace manimo;
using namespace manimo::test;
using nlohmann::json;
namespace fs = std::filesystem;

namespace {

std::string grabs() { return "'" + source_dir() + "/assets/demo/grab'"; }
std::string grab(const std::string& name) {
  return "'" + source_dir() + "/assets/demo/grab/" + name + ".bvh'";
}

// Checks a failed run: exit 1, nothing on stdout, stderr's last line is `message`.
void check_error(const RunResult& r, const std::string& message) {
  CHECK(r.exit_code == 1);
  CHECK(r.out == "");
  std::string err = r.err;
  while (!err.empty() && err.back() == '\n') err.pop_back();
  const size_t nl = err.rfind('\n');
  CHECK(err.substr(nl == std::string::npos ? 0 : nl + 1) == message);
}

// One space built once for the whole file (the demo grabs, 300 samples).
const std::string& grab_space() {
  static const std::string path = [] {
    const std::string p = temp_dir("cli-space") + "/grabs.space";
    const RunResult r =
        run_manimo("build " + grabs() + " -o '" + p + "' --samples 300 --cycle none --seed 5");
    REQUIRE_MESSAGE(r.exit_code == 0, r.err);
    return p;
  }();
  return path;
}

}  // namespace

TEST_CASE("build prints a one-line JSON summary and progress on stderr") {
  const std::string dir = temp_dir("cli-build");
  const RunResult r =
      run_manimo("build " + grabs() + " -o '" + dir + "/g.space' --samples 200 --cycle none");
  REQUIRE_MESSAGE(r.exit_code == 0, r.err);
  CHECK(std::count(r.out.begin(), r.out.end(), '\n') == 1);
  const json j = json::parse(r.out);
  CHECK(j["clips"] == 9);
  CHECK(j["samples"] == 200);
  CHECK(j["dims"] == 2);
  CHECK(j["frames"] == 90);
  CHECK(j["fps"].get<double>() == doctest::Approx(60.0));
  CHECK(j["residual_variance"].size() == 5);
  CHECK(r.err.find("build: ") != std::string::npos);
  CHECK(r.err.find("dense resampling") != std::string::npos);
  CHECK(fs::exists(dir + "/g.space"));
  fs::remove_all(dir);
}

TEST_CASE("the same seed gives the same space file; another seed another one") {
  const std::string dir = temp_dir("cli-seed");
  auto build = [&](const std::string& name, int seed) {
    const RunResult r = run_manimo("build " + grabs() + " -o '" + dir + "/" + name +
                                   "' --samples 250 --cycle none --seed " + std::to_string(seed));
    REQUIRE_MESSAGE(r.exit_code == 0, r.err);
    return *read_file(dir + "/" + name);
  };
  const std::string a = build("a.space", 11), b = build("b.space", 11), c = build("c.space", 12);
  CHECK(a == b);
  CHECK(a != c);
  fs::remove_all(dir);
}

TEST_CASE("info reports counts, parameters, residual variances and the clips") {
  const RunResult r = run_manimo("info '" + grab_space() + "'");
  REQUIRE_MESSAGE(r.exit_code == 0, r.err);
  const json j = json::parse(r.out);
  CHECK(j["version"] == kSpaceFileVersion);
  CHECK(j["clip_count"] == 9);
  CHECK(j["sample_count"] == 300);
  CHECK(j["dense_sample_count"] == 291);
  CHECK(j["dims"] == 2);
  CHECK(j["frames"] == 90);
  CHECK(j["fps"].get<double>() == doctest::Approx(60.0));
  CHECK(j["parameters"]["samples"] == 300);
  CHECK(j["parameters"]["lambda"] == 1.0);
  CHECK(j["parameters"]["seed"] == 5);
  CHECK(j["parameters"]["cycle"] == "none");
  CHECK(j["residual_variance"].size() == 5);
  REQUIRE(j["clips"].size() == 9);
  CHECK(j["clips"][0]["name"] == "grab_high_center");
  CHECK(j["clips"][0]["file"].get<std::string>().find("grab_high_center.bvh") != std::string::npos);
  CHECK(j["clips"][0]["coordinates"].size() == 2);
}

TEST_CASE("synth at a clip's coordinates writes that clip; neighbours and weights reported") {
  const json info = json::parse(run_manimo("info '" + grab_space() + "'").out);
  const json& clip = info["clips"][4];
  char at[100];
  std::snprintf(at, sizeof at, "%.17g,%.17g", clip["coordinates"][0].get<double>(),
                clip["coordinates"][1].get<double>());
  const std::string dir = temp_dir("cli-synth");
  const RunResult r =
      run_manimo("synth '" + grab_space() + "' --at " + at + " -o '" + dir + "/out.bvh'");
  REQUIRE_MESSAGE(r.exit_code == 0, r.err);
  const json j = json::parse(r.out);
  CHECK(j["neighbors"][0]["name"] == clip["name"]);
  CHECK(j["neighbors"][0]["weight"] == 1.0);
  CHECK(j["nearest_distance"] == 0.0);
  CHECK(j["outside"] == false);
  auto bvh = read_bvh(dir + "/out.bvh");
  REQUIRE_MESSAGE(bvh.ok(), bvh.error());
  CHECK(bvh->motion.frame_count == 90);
  CHECK(bvh->motion.joint_count() == 17);

  const RunResult k2 =
      run_manimo("synth '" + grab_space() + "' --at 0,0 -o '" + dir + "/k2.bvh' --neighbors 2");
  REQUIRE_MESSAGE(k2.exit_code == 0, k2.err);
  CHECK(json::parse(k2.out)["neighbors"].size() == 2);
  const RunResult far =
      run_manimo("synth '" + grab_space() + "' --at 40,40 -o '" + dir + "/far.bvh'");
  REQUIRE(far.exit_code == 0);
  CHECK(json::parse(far.out)["outside"] == true);

  // --clip-blend: 32 samples weighed, at most 3 clips blended, reported with their weights.
  const RunResult wide = run_manimo("synth '" + grab_space() + "' --at 0,0 -o '" + dir +
                                    "/wide.bvh' --neighbors 32 --clip-blend 3");
  REQUIRE_MESSAGE(wide.exit_code == 0, wide.err);
  const json w = json::parse(wide.out);
  CHECK(w["neighbors"].size() == 32);
  REQUIRE(w["clips"].is_array());
  CHECK(w["clips"].size() >= 1);
  CHECK(w["clips"].size() <= 3);
  double total = 0;
  for (const json& c : w["clips"]) total += c["weight"].get<double>();
  CHECK(total == doctest::Approx(1.0));
  CHECK_FALSE(json::parse(k2.out).contains("clips"));
  fs::remove_all(dir);
}

TEST_CASE("project places a clip of the space on its own coordinates") {
  const RunResult r = run_manimo("project '" + grab_space() + "' " + grab("grab_low_left") + " " +
                                 grab("grab_high_right"));
  REQUIRE_MESSAGE(r.exit_code == 0, r.err);
  const json info = json::parse(run_manimo("info '" + grab_space() + "'").out);
  std::istringstream lines(r.out);
  std::string line;
  std::vector<json> out;
  while (std::getline(lines, line)) out.push_back(json::parse(line));
  REQUIRE(out.size() == 2);
  CHECK(out[0]["nearest"] == "grab_low_left");
  CHECK(out[0]["distance"].get<double>() < 1e-6);
  CHECK(out[0]["file"].get<std::string>().find("grab_low_left.bvh") != std::string::npos);
  const json& c = info["clips"][4];  // grab_low_left
  REQUIRE(c["name"] == "grab_low_left");
  CHECK(out[0]["coordinates"][0].get<double>() ==
        doctest::Approx(c["coordinates"][0].get<double>()).epsilon(1e-6));
  CHECK(out[0]["coordinates"][1].get<double>() ==
        doctest::Approx(c["coordinates"][1].get<double>()).epsilon(1e-6));
  CHECK(out[1]["nearest"] == "grab_high_right");
}

TEST_CASE("bad inputs: one line, exit 1") {
  const std::string dir = temp_dir("cli-errors");
  const std::string out = " -o '" + dir + "/x.space'";
  check_error(run_manimo("build " + grab("grab_high_left") + " " + grab("grab_low_left") + out),
              "preprocessing needs at least 3 clips, got 2");
  MANIMO_REQUIRE_BANDAI(bandai);
  const std::string walk = "'" + bandai + "/dataset-2_walk_active_001.bvh'";
  check_error(
      run_manimo("build " + grabs() + " " + walk + out),
      "skeletons differ between " + source_dir() + "/assets/demo/grab/grab_high_center.bvh and " +
          bandai +
          "/dataset-2_walk_active_001.bvh: joint 0 is 'Hips' in one and 'joint_Root' in the other");
  check_error(run_manimo("build " + grabs() + out + " --epsilon 0.001 --cycle none"),
              "ISOMAP: the epsilon graph (epsilon 0.001) has 9 connected components; use a larger "
              "epsilon or --neighbors");
  check_error(run_manimo("build " + grabs() + out + " --lambda 4"),
              "lambda must be between 0.5 and 3 (got 4)");
  check_error(run_manimo("build " + grabs() + out + " --lambda 0.3"),
              "lambda must be between 0.5 and 3 (got 0.3)");
  check_error(run_manimo("build " + grabs() + out + " --neighbors 3 --epsilon 1"),
              "give either neighbors or epsilon, not both");
  check_error(run_manimo("build " + grabs() + out + " --cycle maybe"),
              "--cycle must be auto or none (got 'maybe')");
  check_error(run_manimo("build " + grabs() + out + " --frames 1"),
              "frames must be between 2 and 10000 (got 1)");
  check_error(run_manimo("build " + grabs() + out + " --samples -5"),
              "samples must be between 0 and 10000 (the dense set is re-embedded with n^2 "
              "memory) (got -5)");
  check_error(run_manimo("build " + grabs() + out + " --samples 20000"),
              "samples must be between 0 and 10000 (the dense set is re-embedded with n^2 "
              "memory) (got 20000)");
  check_error(run_manimo("build " + grabs() + out + " --dims 0"),
              "dims must be between 1 and 10 (got 0)");
  check_error(run_manimo("build " + grabs() + out + " --time-limit -1"),
              "time-limit must be a finite number of seconds, 0 or more (got -1)");
  check_error(run_manimo("build /nonexistent/walks" + out),
              "/nonexistent/walks: no such file or folder");
  check_error(run_manimo("build '" + dir + "'" + out),
              dir + ": no clip files (.bvh, .fbx, .gltf, .glb, .dae) in this folder");
  CHECK_FALSE(fs::exists(dir + "/x.space"));

  const std::string space = grab_space();
  const std::string bvh = " -o '" + dir + "/o.bvh'";
  check_error(run_manimo("synth '" + space + "' --at 1,abc" + bvh),
              "--at: 'abc' is not a number (expected X,Y[,...])");
  check_error(run_manimo("synth '" + space + "' --at 1,,2" + bvh),
              "--at: '' is not a number (expected X,Y[,...])");
  check_error(run_manimo("synth '" + space + "' --at 1" + bvh),
              "--at: the space has 2 dimensions, got 1 coordinates");
  check_error(run_manimo("synth '" + space + "' --at 1,2,3" + bvh),
              "--at: the space has 2 dimensions, got 3 coordinates");
  check_error(run_manimo("synth '" + space + "' --at nan,1" + bvh),
              "--at: 'nan' is not a number (expected X,Y[,...])");
  check_error(run_manimo("synth '" + space + "' --at 0,0 --neighbors 0" + bvh),
              "--neighbors must be at least 1 (got 0)");
  check_error(run_manimo("synth '" + space + "' --at 0,0 --clip-blend -2" + bvh),
              "--clip-blend must be at least 0 (got -2)");
  CHECK_FALSE(fs::exists(dir + "/o.bvh"));

  // Corrupt and truncated space files, through every command that reads one.
  const std::string bytes = *read_file(space);
  std::string flipped = bytes;
  flipped[bytes.size() / 3] ^= 4;
  REQUIRE(write_file_atomically(dir + "/flipped.space", flipped).ok());
  REQUIRE(write_file_atomically(dir + "/short.space", bytes.substr(0, 1000)).ok());
  const std::string f = dir + "/flipped.space", t = dir + "/short.space";
  check_error(run_manimo("synth '" + f + "' --at 0,0" + bvh),
              f + ": corrupt space file (checksum mismatch; the file was damaged)");
  check_error(run_manimo("info '" + f + "'"),
              f + ": corrupt space file (checksum mismatch; the file was damaged)");
  check_error(run_manimo("project '" + t + "' " + grab("grab_low_left")),
              t + ": truncated space file (968 of " + std::to_string(bytes.size() - 32) +
                  " payload bytes)");
  check_error(run_manimo("info '" + dir + "/none.space'"),
              dir + "/none.space: cannot open: No such file or directory");
  check_error(
      run_manimo("info " + grab("grab_low_left").substr(0, grab("grab_low_left").size() - 5) +
                 ".json'"),
      source_dir() +
          "/assets/demo/grab/grab_low_left.json: not a Manimo space file (no MANIMO-SPACE header)");

  // project: a clip of another skeleton.
  check_error(run_manimo("project '" + space + "' " + walk),
              bandai +
                  "/dataset-2_walk_active_001.bvh: its skeleton differs from the space's: joint 0 "
                  "is 'Hips' in one and "
                  "'joint_Root' in the other");
  fs::remove_all(dir);
}

TEST_CASE("project held-out Bandai walks: each lands next to its own style") {
  MANIMO_REQUIRE_BANDAI(bandai);
  std::string inputs, held_out;
  int held = 0;
  for (const std::string& f : bandai_files("_walk_")) {
    if (f.find("_005.bvh") != std::string::npos) {
      held_out += " '" + f + "'";
      ++held;
    } else {
      inputs += " '" + f + "'";
    }
  }
  REQUIRE(held == 7);
  const std::string dir = temp_dir("cli-project");
  const RunResult b = run_manimo("build" + inputs + " -o '" + dir + "/w.space' --samples 500");
  REQUIRE_MESSAGE(b.exit_code == 0, b.err);
  const RunResult r = run_manimo("project '" + dir + "/w.space'" + held_out);
  REQUIRE_MESSAGE(r.exit_code == 0, r.err);
  const json info = json::parse(run_manimo("info '" + dir + "/w.space'").out);
  std::istringstream lines(r.out);
  std::string line;
  int same_style_nearest = 0, same_style_in_space = 0, count = 0;
  double isomap_total = 0, refined_total = 0;
  while (std::getline(lines, line)) {
    const json j = json::parse(line);
    const std::string file = j["file"];
    const std::string style =
        file.substr(file.find("_walk_") + 6, file.find("_005") - file.find("_walk_") - 6);
    same_style_nearest +=
        j["nearest"].get<std::string>().find("_walk_" + style + "_") != std::string::npos ? 1 : 0;
    // The source clip nearest to the projected coordinates in the space.
    double best = 1e300;
    std::string best_name;
    for (const json& c : info["clips"]) {
      const double dx = c["coordinates"][0].get<double>() - j["coordinates"][0].get<double>();
      const double dy = c["coordinates"][1].get<double>() - j["coordinates"][1].get<double>();
      if (dx * dx + dy * dy < best) best = dx * dx + dy * dy, best_name = c["name"];
    }
    same_style_in_space += best_name.find("_walk_" + style + "_") != std::string::npos ? 1 : 0;
    // Refined from the ISOMAP point to where synthesis is nearer the clip, never farther.
    REQUIRE(j.contains("isomap_coordinates"));
    const double before = j["synthesis_distance"]["isomap"],
                 after = j["synthesis_distance"]["refined"];
    CHECK(after <= before);
    isomap_total += before, refined_total += after;
    ++count;
  }
  CHECK(count == 7);
  MESSAGE("synthesis at the projected points, feature distance to the held-out walks: "
          << isomap_total / 7 << " at the ISOMAP points, " << refined_total / 7 << " refined");
  CHECK(refined_total < 0.95 * isomap_total);
  const RunResult plain = run_manimo("project '" + dir + "/w.space'" + held_out + " --no-refine");
  REQUIRE_MESSAGE(plain.exit_code == 0, plain.err);
  const json first = json::parse(plain.out.substr(0, plain.out.find('\n')));
  CHECK_FALSE(first.contains("isomap_coordinates"));
  CHECK_FALSE(first.contains("synthesis_distance"));
  MESSAGE("held-out walks: nearest clip (feature distance) of the same style "
          << same_style_nearest << "/7; nearest clip in the space of the same style "
          << same_style_in_space << "/7");
  CHECK(same_style_nearest >= 6);
  CHECK(same_style_in_space >= 6);
  fs::remove_all(dir);
}

TEST_CASE("info reports the version of the file, not of this build") {
  // The same space as a version-3 file: no projection terms (the current payload without its
  // trailing "no terms" count and, from version 5, the empty kept effector's name).
  auto space = load_space(grab_space());
  REQUIRE_MESSAGE(space.ok(), space.error());
  space->projection = ProjectionTerms{};
  space->parameters.keep_effector.clear();
  const std::string v5 = encode_space(*space);
  const std::string v3 = space_file_with_payload(
      std::string_view(v5).substr(kSpaceFileHeaderBytes, v5.size() - kSpaceFileHeaderBytes - 8),
      kSpaceFileVersionClipFrameTimes);
  const std::string path = temp_dir("cli-info-v3") + "/old.space";
  REQUIRE(write_file_atomically(path, v3).ok());
  const RunResult r = run_manimo("info '" + path + "'");
  REQUIRE_MESSAGE(r.exit_code == 0, r.err);
  CHECK(json::parse(r.out)["version"] == 3);
}
