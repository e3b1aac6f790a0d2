// The committed demo library (assets/demo/): the generator still reproduces it byte for
// byte, the files read back through the BVH reader, and the files themselves (BVH plus
// sidecar JSON, without the generator) meet the library's promises.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>

#include "core/base/atomic_file.h"
#include "core/bvh/bvh.h"
#include "core/demo/demo_library.h"
#include "core/demo/demo_skeleton.h"
#include "core/demo/demo_spaces.h"
#include "core/motion/kinematics.h"
#include "core/prep/preprocess.h"
#include "core/space/space_file.h"
#include "test_support.h"

using namespace manimo;
namespace fs = std::filesystem;
namespace dj = demo_joint;

namespace {
std::string demo_dir() { return test::source_dir() + "/assets/demo"; }

// Relative path -> contents of every file under dir.
std::map<std::string, std::string> files_under(const std::string& dir) {
  std::map<std::string, std::string> out;
  if (!fs::is_directory(dir)) return out;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) {
      const auto text = read_file(e.path().string());
      out[fs::relative(e.path(), dir).string()] = text ? *text : std::string("<unreadable>");
    }
  return out;
}

// 1-based line number of the first difference between two texts.
int first_different_line(const std::string& a, const std::string& b) {
  const size_t n = std::min(a.size(), b.size());
  size_t i = 0;
  while (i < n && a[i] == b[i]) ++i;
  return 1 + static_cast<int>(std::count(a.begin(), a.begin() + static_cast<long>(i), '\n'));
}

nlohmann::json read_json(const std::string& path) {
  const auto text = read_file(path);
  if (!text) FAIL(text.error());
  return nlohmann::json::parse(*text);
}

Motion read_motion(const std::string& path) {
  auto r = read_bvh(path);
  if (!r) FAIL(r.error());
  CHECK(r->warnings.empty());
  return std::move(r->motion);
}

double sole_height_cm(const WorldPose& p, int foot) {
  return std::min(p.end_sites[foot].y(), p.positions[foot].y() - DemoBody::ankle_height_cm);
}
}  // namespace

TEST_CASE("generate-demo reproduces the committed assets/demo byte for byte") {
  const auto committed = files_under(demo_dir());
  REQUIRE_MESSAGE(!committed.empty(),
                  "assets/demo is missing; run: manimo generate-demo assets/demo");
  const std::string out = test::temp_dir("demo");
  const test::RunResult r = test::run_manimo("generate-demo '" + out + "'");
  CHECK(r.exit_code == 0);
  CHECK(r.err == "");
  CHECK(r.out.find("wrote 30 clips and 3 spaces (68 files, ") == 0);
  const auto generated = files_under(out);
  CHECK(generated.size() == 68);  // 30 x (.bvh + .json), README, library.json, 3 x spaces/
  for (const char* group : {"grab", "walk", "step_over"})
    CHECK_MESSAGE(generated.count(std::string("spaces/") + group + ".space") == 1, group);
  for (const auto& [generated_name, text] : generated) {
    const std::string& name = generated_name;  // doctest's message lambdas capture it
    const auto it = committed.find(name);
    CHECK_MESSAGE(it != committed.end(), "generated but not committed: assets/demo/" << name);
    if (it != committed.end() && it->second != text)
      FAIL_CHECK("assets/demo/" << name << " differs from the generator's output from line "
                                << first_different_line(it->second, text)
                                << "; regenerate with: manimo generate-demo assets/demo");
  }
  for (const auto& [committed_name, text] : committed) {
    const std::string& name = committed_name;  // doctest's message lambdas capture it
    CHECK_MESSAGE(generated.count(name) == 1,
                  "committed but no longer generated: assets/demo/" << name);
  }
  size_t bytes = 0;
  for (const auto& [name, text] : committed) bytes += text.size();
  std::printf("assets/demo: %zu files, %zu bytes\n", committed.size(), bytes);
  fs::remove_all(out);
}

TEST_CASE("the committed clips read back with the demo skeleton and FK-match the generator") {
  const std::vector<DemoClip> clips = make_demo_clips();
  REQUIRE(clips.size() == 30);
  double worst_cm = 0;
  for (const DemoClip& c : clips) {
    const Motion m = read_motion(demo_dir() + "/" + c.group + "/" + c.name + ".bvh");
    CHECK(skeleton_difference(m.skeleton(), demo_skeleton()) == "");
    REQUIRE(m.frame_count == c.motion.frame_count);
    CHECK(m.frame_time_s == c.motion.frame_time_s);
    for (int f = 0; f < m.frame_count; ++f) {
      const WorldPose a = forward_kinematics(m, f), b = forward_kinematics(c.motion, f);
      for (int j = 0; j < m.joint_count(); ++j)
        worst_cm = std::max({worst_cm, (a.positions[j] - b.positions[j]).norm(),
                             (a.end_sites[j] - b.end_sites[j]).norm()});
    }
  }
  CHECK(worst_cm < 1e-4);
  std::printf("demo round trip: max FK difference file vs generator %.3e cm\n", worst_cm);
}

TEST_CASE("library.json lists the three groups and every file exists with its sidecar") {
  const nlohmann::json index = read_json(demo_dir() + "/library.json");
  REQUIRE(index["groups"].size() == 3);
  const std::pair<const char*, size_t> expected[3] = {{"grab", 9}, {"walk", 12}, {"step-over", 9}};
  for (int g = 0; g < 3; ++g) {
    const nlohmann::json& group = index["groups"][g];
    CHECK(group["type"] == expected[g].first);
    CHECK(group["clips"].size() == expected[g].second);
    for (const nlohmann::json& clip : group["clips"]) {
      const std::string bvh = clip["bvh"], sidecar = clip["sidecar"];
      CHECK(fs::is_regular_file(demo_dir() + "/" + bvh));
      const nlohmann::json params = read_json(demo_dir() + "/" + sidecar);
      CHECK(params["type"] == group["type"]);
      CHECK(params["name"] == clip["name"]);
      CHECK(fs::path(bvh).filename().string() == params["file"].get<std::string>());
    }
  }
  CHECK(index["groups"][0]["name"] == "grabs");
  CHECK(index["groups"][1]["name"] == "walks");
  CHECK(index["groups"][2]["name"] == "step-overs");
}

TEST_CASE("committed grab files: the right wrist ends within 1 cm of the sidecar's target") {
  double worst = 0;
  for (const auto& e : fs::directory_iterator(demo_dir() + "/grab")) {
    if (e.path().extension() != ".json") continue;
    const nlohmann::json p = read_json(e.path().string());
    const Motion m = read_motion((e.path().parent_path() / p["file"].get<std::string>()).string());
    const Eigen::Vector3d target(p["target_cm"][0], p["target_cm"][1], p["target_cm"][2]);
    const double err =
        (forward_kinematics(m, m.frame_count - 1).positions[dj::right_hand] - target).norm();
    CHECK_MESSAGE(err < 1.0, e.path().string());
    worst = std::max(worst, err);
  }
  std::printf("committed grabs: max final wrist error %.3e cm\n", worst);
}

TEST_CASE("committed walk files: feet planted while down, root speed as in the sidecar") {
  double worst = 0;
  int files = 0;
  for (const auto& e : fs::directory_iterator(demo_dir() + "/walk")) {
    if (e.path().extension() != ".json") continue;
    ++files;
    const nlohmann::json p = read_json(e.path().string());
    const Motion m = read_motion((e.path().parent_path() / p["file"].get<std::string>()).string());
    const double dz =
        m.translation(m.frame_count - 1, dj::hips).z() - m.translation(0, dj::hips).z();
    CHECK(dz / ((m.frame_count - 1) * m.frame_time_s) ==
          doctest::Approx(p["speed_cm_s"].get<double>()));
    for (int foot : {dj::left_foot, dj::right_foot}) {
      // Contact found from the file alone: the toe and the ankle at their standing heights.
      int runs = 0;
      bool was_down = false;
      Eigen::Vector3d at = Eigen::Vector3d::Zero();
      for (int f = 0; f < m.frame_count; ++f) {
        const WorldPose w = forward_kinematics(m, f);
        const bool down = w.end_sites[foot].y() < 0.05 &&
                          w.positions[foot].y() < DemoBody::ankle_height_cm + 0.05;
        if (down && !was_down) {
          ++runs;
          at = w.positions[foot];
        }
        if (down) worst = std::max(worst, (w.positions[foot] - at).norm());
        was_down = down;
      }
      CHECK(runs >= p["cycles"].get<int>());
      CHECK(runs <= p["cycles"].get<int>() + 1);
    }
  }
  CHECK(files == 12);
  CHECK(worst < 1.0);
  std::printf("committed walks: max stance-foot slide %.3e cm\n", worst);
}

TEST_CASE("committed step-over files: each foot's peak sole height matches its clearance") {
  int files = 0;
  for (const auto& e : fs::directory_iterator(demo_dir() + "/step_over")) {
    if (e.path().extension() != ".json") continue;
    ++files;
    const nlohmann::json p = read_json(e.path().string());
    const Motion m = read_motion((e.path().parent_path() / p["file"].get<std::string>()).string());
    const double h = p["obstacle"]["height_cm"];
    for (const auto& [foot, key] : {std::make_pair(int(dj::left_foot), "left"),
                                    std::make_pair(int(dj::right_foot), "right")}) {
      double peak = -1e9;
      for (int f = 0; f < m.frame_count; ++f)
        peak = std::max(peak, sole_height_cm(forward_kinematics(m, f), foot));
      const double clearance = p[std::string(key) + "_clearance_cm"];
      CHECK_MESSAGE(peak > h, e.path().string());
      CHECK_MESSAGE(peak == doctest::Approx(h + clearance).epsilon(0.01), e.path().string());
    }
  }
  CHECK(files == 9);
}

TEST_CASE("preprocessing the committed groups: one cycle of each walk with the sidecar's period") {
  const nlohmann::json index = read_json(demo_dir() + "/library.json");
  for (const nlohmann::json& group : index["groups"]) {
    std::vector<SourceClip> clips;
    std::vector<nlohmann::json> sidecars;
    for (const nlohmann::json& clip : group["clips"]) {
      const std::string bvh = demo_dir() + "/" + clip["bvh"].get<std::string>();
      clips.push_back({clip["name"], bvh, read_motion(bvh)});
      sidecars.push_back(read_json(demo_dir() + "/" + clip["sidecar"].get<std::string>()));
    }
    const auto r = preprocess(clips, PreprocessOptions{});
    REQUIRE_MESSAGE(r.ok(), (r.ok() ? std::string() : r.error()));
    const bool walks = group["type"] == "walk";
    INFO(group["name"].get<std::string>());
    CHECK(r->cyclic == walks);
    for (size_t i = 0; i < clips.size(); ++i) {
      const PreparedClip& c = r->clips[i];
      CHECK(c.cut_cycle == walks);
      if (walks) {
        INFO(c.name);
        const double cycle_s = sidecars[i]["cycle_s"];
        CHECK(c.period_s == doctest::Approx(cycle_s).epsilon(0.01));
        CHECK(c.cycle_end - c.cycle_begin == std::lround(cycle_s * 60));
      }
    }
  }
}

TEST_CASE("the committed prebuilt spaces: keys match the clips, clip files are relative") {
  Result<std::vector<DemoSpaceSpec>> specs = read_demo_space_specs(demo_dir());
  REQUIRE_MESSAGE(specs.ok(), (specs.ok() ? "" : specs.error()));
  REQUIRE(specs->size() == 3);
  CHECK((*specs)[0].name == "grabs");
  CHECK((*specs)[0].parameters.cycle == CycleMode::None);
  CHECK((*specs)[1].parameters.cycle == CycleMode::Auto);
  for (const DemoSpaceSpec& spec : *specs) {
    INFO(spec.name);
    Result<std::string> key = demo_space_key(demo_dir(), spec);
    REQUIRE(key.ok());
    CHECK(key->size() == 16);
    CHECK(demo_prebuilt_key(demo_dir(), spec) == *key);
    // The key does not depend on where the library lives: a copy elsewhere gives the same.
    const std::string copy = test::temp_dir("demo-key");
    fs::copy(demo_dir(), copy, fs::copy_options::recursive | fs::copy_options::overwrite_existing);
    CHECK(*demo_space_key(copy, spec) == *key);
    // ...but any clip byte or parameter changes it.
    DemoSpaceSpec other = spec;
    other.parameters.samples += 1;
    CHECK(*demo_space_key(demo_dir(), other) != *key);
    const std::string clip = copy + "/" + spec.files[0];
    REQUIRE(write_file_atomically(clip, *read_file(clip) + " ").ok());
    CHECK(*demo_space_key(copy, spec) != *key);
    fs::remove_all(copy);
    Result<Space> space = load_space(demo_prebuilt_space_path(demo_dir(), spec));
    REQUIRE_MESSAGE(space.ok(), (space.ok() ? "" : space.error()));
    CHECK(space->clips.size() == spec.files.size());
    for (size_t i = 0; i < space->clips.size(); ++i) CHECK(space->clips[i].file == spec.files[i]);
    // --samples counts the resampled set; the builder may add placed samples to fill holes.
    CHECK(space->sample_count() - space->placed_samples == spec.parameters.samples);
    CHECK(space->parameters.time_limit_s == spec.parameters.time_limit_s);
    CHECK(space->parameters.seed == spec.parameters.seed);
  }
  CHECK_FALSE(demo_space_key("/nonexistent", (*specs)[0]).ok());
}

TEST_CASE("generate-demo into an unusable directory fails with one line naming it") {
  const std::string dir = test::temp_dir("demo-bad");
  const std::string blocker = dir + "/file";
  REQUIRE(write_file_atomically(blocker, "not a directory").ok());
  const test::RunResult r = test::run_manimo("generate-demo '" + blocker + "'");
  CHECK(r.exit_code == 1);
  CHECK(r.out == "");
  CHECK(r.err.rfind(blocker + "/grab: cannot create directory: ", 0) == 0);
  CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
  const test::RunResult missing = test::run_manimo("generate-demo");
  CHECK(missing.exit_code != 0);
  CHECK(missing.err.find("DIR") != std::string::npos);
  fs::remove_all(dir);
}
