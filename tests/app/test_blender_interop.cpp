// Manimo's files in a real client, and a real client's files in Manimo: Blender 3.4
// (Debian's package, run headless) imports Manimo's synthesised BVH and glTF and its world
// joint positions are compared with Manimo's FK on every frame; Blender's FBX, glTF and
// Collada copies of the Bandai walks (made here, never committed) read onto their BVH
// sources and build the same space. Skips with a message when blender is not installed
// (scripts/install-deps.sh installs it) or the Bandai data is absent.
#include <doctest/doctest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/base/atomic_file.h"
#include "core/bvh/bvh.h"
#include "core/bvh/clip_file.h"
#include "core/bvh/clip_inputs.h"
#include "core/motion/kinematics.h"
#include "core/space/space_builder.h"
#include "procrustes.h"
#include "test_support.h"

using namespace manimo;
namespace fs = std::filesystem;

namespace {

bool have_blender() { return std::system("command -v blender >/dev/null 2>&1") == 0; }

#define MANIMO_REQUIRE_BLENDER()                                                         \
  if (!have_blender()) {                                                                 \
    MESSAGE("SKIPPED: blender is not installed (bash scripts/install-deps.sh adds it)"); \
    return;                                                                              \
  }

std::string blender_script(const std::string& name) {
  return test::source_dir() + "/scripts/blender/" + name;
}

// Runs a Blender script headless; on failure the test fails with the log's tail.
void run_blender(const std::string& script, const std::string& args, const std::string& log) {
  const std::string cmd = "blender -b --factory-startup --python '" + blender_script(script) +
                          "' -- " + args + " > '" + log + "' 2>&1";
  const int rc = std::system(cmd.c_str());
  if (rc != 0) {
    auto text = read_file(log);
    const std::string t = text.ok() ? *text : "";
    FAIL("blender failed (" << rc << "): " << t.substr(t.size() > 3000 ? t.size() - 3000 : 0));
  }
}

std::string quoted(const std::string& s) { return "'" + s + "'"; }

// Blender's world positions of `file` against `motion`'s FK, by joint name; the worst.
double blender_vs_fk(const std::string& file, const Motion& motion, const std::string& dir) {
  const std::string json_path = dir + "/" + fs::path(file).filename().string() + ".json";
  run_blender("world_positions.py",
              quoted(file) + " " + std::to_string(motion.fps()) + " " + quoted(json_path),
              json_path + ".log");
  std::ifstream in(json_path);
  const nlohmann::json j = nlohmann::json::parse(in);
  REQUIRE(j["frames"].get<int>() == motion.frame_count);
  double worst = 0;
  int compared = 0;
  for (int k = 0; k < motion.joint_count(); ++k) {
    const std::string& name = motion.skeleton().joints[k].name;
    REQUIRE_MESSAGE(j["joints"].contains(name), name);
    const auto& track = j["joints"][name];
    for (int f = 0; f < motion.frame_count; ++f) {
      const WorldPose pose = forward_kinematics(motion, f);
      const Eigen::Vector3d b(track[f][0].get<double>(), track[f][1].get<double>(),
                              track[f][2].get<double>());
      worst = std::max(worst, (pose.positions[k] - b).norm());
      ++compared;
    }
  }
  CHECK(compared == motion.frame_count * motion.joint_count());
  return worst;
}

double worst_by_name(const Motion& a, const Motion& b) {
  REQUIRE(a.frame_count == b.frame_count);
  double worst = 0;
  for (int f = 0; f < a.frame_count; ++f) {
    const WorldPose pa = forward_kinematics(a, f), pb = forward_kinematics(b, f);
    for (int j = 0; j < b.joint_count(); ++j) {
      const int k = a.skeleton().find(b.skeleton().joints[j].name);
      REQUIRE_MESSAGE(k >= 0, b.skeleton().joints[j].name);
      worst = std::max(worst, (pa.positions[k] - pb.positions[j]).norm());
    }
  }
  return worst;
}

}  // namespace

TEST_CASE("Blender imports Manimo's synthesised BVH and glTF onto Manimo's FK") {
  MANIMO_REQUIRE_BLENDER();
  const std::string dir = test::temp_dir("blender_outputs");
  const std::string space = test::source_dir() + "/assets/demo/spaces/walk.space";
  const std::string bvh = dir + "/synth.bvh", glb = dir + "/synth.glb", gltf = dir + "/synth.gltf";
  for (const std::string& out : {bvh, glb, gltf}) {
    const test::RunResult r =
        test::run_manimo("synth '" + space + "' --at 0.1,0.05 -o '" + out + "'");
    REQUIRE_MESSAGE(r.exit_code == 0, r.err);
  }
  auto motion = read_bvh(bvh);
  REQUIRE(motion.ok());
  const Motion& m = motion->motion;
  // The rest pose stands where the animation starts, so both coincide in Blender.
  CHECK((m.skeleton().joints[0].offset - m.translation(0, 0)).norm() < 1e-9);
  for (const std::string& file : {bvh, glb, gltf}) {
    const double worst = blender_vs_fk(file, m, dir);
    MESSAGE(fs::path(file).filename().string() << ": Blender vs Manimo FK, worst " << worst
                                               << " cm over " << m.frame_count << " frames");
    CHECK(worst < 0.01);
  }
}

TEST_CASE("Blender's Z-up metre BVH export of a Manimo clip reads upright in centimetres") {
  MANIMO_REQUIRE_BLENDER();
  const std::string dir = test::temp_dir("blender_zup");
  const std::string src = test::source_dir() + "/assets/demo/walk/walk_big_arm_swing_1.bvh";
  run_blender("make_fixtures.py", quoted(dir) + " bvh " + quoted(src), dir + "/log");
  auto copy = read_clip_file(dir + "/walk_big_arm_swing_1.bvh");
  REQUIRE_MESSAGE(copy.ok(), copy.error());
  CHECK(copy->source == ClipConvention{UpAxis::Z, LengthUnit::Metre});
  auto source = read_clip_file(src);
  REQUIRE(source.ok());
  const double worst = worst_by_name(source->motion, copy->motion);
  MESSAGE("Blender Z-up m BVH vs source: worst " << worst << " cm");
  CHECK(worst < 0.01);
}

// The copies carry the bind pose (make_fixtures.py skins a small mesh to the armature), which
// the reader takes as the rest pose, so their local rotations, Manimo's features, are the
// BVH's and the space is the same.
TEST_CASE(
    "Blender's FBX, glTF and Collada copies of the Bandai walks read onto the BVH and build its "
    "space") {
  MANIMO_REQUIRE_BLENDER();
  MANIMO_REQUIRE_BANDAI(bandai);
  const std::vector<std::string> walks = test::bandai_files("_walk_");
  REQUIRE(walks.size() == 35);
  const std::string dir = test::temp_dir("blender_bandai");
  std::string args = quoted(dir) + " cycle";
  for (const std::string& w : walks) args += " " + quoted(w);
  run_blender("make_fixtures.py", args, dir + "/log");  // walk i: fbx, glb, dae by i mod 3

  std::vector<std::string> copies;
  const char* ext[] = {".fbx", ".glb", ".dae"};
  for (size_t i = 0; i < walks.size(); ++i)
    copies.push_back(dir + "/" + fs::path(walks[i]).stem().string() + ext[i % 3]);
  std::vector<std::string> warnings, notes;
  auto from_bvh = read_source_clips(walks, warnings, notes);
  auto from_copies = read_source_clips(copies, warnings, notes);
  REQUIRE_MESSAGE(from_bvh.ok(), from_bvh.error());
  REQUIRE_MESSAGE(from_copies.ok(), from_copies.error());
  double worst[3] = {0, 0, 0};
  for (size_t i = 0; i < walks.size(); ++i) {
    CAPTURE(copies[i]);
    const double w = worst_by_name((*from_bvh)[i].motion, (*from_copies)[i].motion);
    worst[i % 3] = std::max(worst[i % 3], w);
    CHECK(w < 0.01);
  }
  MESSAGE("worst world joint distance over all frames: FBX "
          << worst[0] << " cm, glTF " << worst[1] << " cm, Collada " << worst[2] << " cm");
  SpaceParameters p;
  p.samples = 0;
  auto a = build_space(*from_bvh, p);
  auto b = build_space(*from_copies, p);
  REQUIRE_MESSAGE(a.ok(), a.error());
  REQUIRE_MESSAGE(b.ok(), b.error());
  const double e = test::procrustes_error(a->clip_coords, b->clip_coords);
  MESSAGE("clip coordinates, copies vs BVH: relative Procrustes error " << e);
  CHECK(e < 1e-4);
}

TEST_CASE("an FBX of a bare armature reads onto the BVH in world space and says it has no rest") {
  MANIMO_REQUIRE_BLENDER();
  const std::string dir = test::temp_dir("blender_bare_fbx");
  const std::string src = test::source_dir() + "/assets/demo/walk/walk_catwalk_1.bvh";
  run_blender("make_fixtures.py", quoted(dir) + " fbx --frames 30 --no-skin " + quoted(src),
              dir + "/log");
  const std::string path = dir + "/walk_catwalk_1.fbx";
  auto copy = read_clip_file(path);
  REQUIRE_MESSAGE(copy.ok(), copy.error());
  REQUIRE(copy->warnings.size() == 1);
  CHECK(copy->warnings[0] ==
        path +
            ": no bind pose (no mesh is skinned to the skeleton): the rest pose is the bone "
            "nodes' transforms, which exporters such as Blender's write at the current frame; "
            "joint rotations are measured from it");
  auto source = read_clip_file(src);
  REQUIRE(source.ok());
  Motion head = source->motion;
  head.frame_count = 30;
  head.rotations.resize(static_cast<size_t>(30) * head.joint_count());
  head.translations.resize(static_cast<size_t>(30) * head.joint_count());
  const double worst = worst_by_name(head, copy->motion);
  MESSAGE("bare-armature FBX vs source: worst " << worst << " cm");
  CHECK(worst < 0.01);
}
