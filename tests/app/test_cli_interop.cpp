// `manimo info`, `convert`, `build` and `synth` on other formats and conventions, run as a
// user runs them: glTF out of synth and convert, FBX/glTF/Collada in, Z-up and metre
// clips with --up/--unit, and files with two ROOT hierarchies.
#include <doctest/doctest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "bvh_small_fixture.h"
#include "core/base/atomic_file.h"
#include "core/bvh/bvh.h"
#include "core/bvh/clip_file.h"
#include "core/motion/kinematics.h"
#include "restyled_motion.h"
#include "test_support.h"

using namespace manimo;
namespace fs = std::filesystem;

namespace {

std::string q(const std::string& s) { return "'" + s + "'"; }

using test::restyled;

}  // namespace

TEST_CASE("info reads glTF, FBX and Collada and says the format and convention") {
  for (const char* name : {"walk_catwalk_1.glb", "walk_catwalk_1.fbx", "walk_catwalk_1.dae",
                           "walk_catwalk_1_zup_m.bvh"}) {
    CAPTURE(name);
    const auto r = test::run_manimo("info " + q(test::fixture(std::string("interop/") + name)));
    REQUIRE_MESSAGE(r.exit_code == 0, r.err);
    const auto j = nlohmann::json::parse(r.out);
    CHECK(j["joints"] == 17);
    CHECK(j["frames"] == 30);
    CHECK(j["fps"].get<double>() == doctest::Approx(60).epsilon(1e-4));  // BVH: 0.016667 s
    const std::string fmt = j["format"];
    const std::string up = j["up"];
    const std::string unit = j["unit"];
    if (fs::path(name).extension() == ".bvh") {
      CHECK(fmt == "BVH");
      CHECK(up == "z");
      CHECK(unit == "m");
    } else {
      CHECK(fmt == (fs::path(name).extension() == ".glb"   ? "glTF"
                    : fs::path(name).extension() == ".fbx" ? "FBX"
                                                           : "Collada"));
      CHECK(up == "y");
    }
  }
  const auto forced = test::run_manimo("info --up y --unit cm " +
                                       q(test::fixture("interop/walk_catwalk_1_zup_m.bvh")));
  REQUIRE_MESSAGE(forced.exit_code == 0, forced.err);
  CHECK(nlohmann::json::parse(forced.out)["up"] == "y");
  CHECK(nlohmann::json::parse(forced.out)["unit"] == "cm");
  const auto bad = test::run_manimo("info --up x " + q(test::fixture("chain.bvh")));
  CHECK(bad.exit_code == 1);
  CHECK(bad.err == "--up must be auto, y or z (got 'x')\n");
}

TEST_CASE("convert keeps both ROOT hierarchies and turns glTF into BVH") {
  const std::string dir = test::temp_dir("cli_interop_convert");
  const std::string two = dir + "/two.bvh";
  REQUIRE(write_file_atomically(two, test::kTwoRoots).ok());
  auto r = test::run_manimo("convert " + q(two) + " " + q(dir + "/two_out.bvh"));
  REQUIRE_MESSAGE(r.exit_code == 0, r.err);
  CHECK(r.out == dir + "/two_out.bvh: wrote 3 joints, 3 frames\n");
  auto back = read_bvh(dir + "/two_out.bvh");
  REQUIRE_MESSAGE(back.ok(), back.error());
  CHECK(back->motion.skeleton().joints[0].name == "Hips");
  CHECK(back->motion.skeleton().joints[2].name == "Prop");
  CHECK(back->motion.skeleton().joints[2].parent == -1);
  auto info = test::run_manimo("info " + q(two));
  CHECK(nlohmann::json::parse(info.out)["hierarchies"] == 2);

  // FBX in, BVH out: in the source's convention (FBX from Blender: Y-up, cm).
  r = test::run_manimo("convert " + q(test::fixture("interop/walk_catwalk_1.fbx")) + " " +
                       q(dir + "/from_fbx.bvh"));
  REQUIRE_MESSAGE(r.exit_code == 0, r.err);
  auto fbx = read_bvh(dir + "/from_fbx.bvh");
  auto src = read_bvh(test::source_dir() + "/assets/demo/walk/walk_catwalk_1.bvh");
  REQUIRE(fbx.ok());
  REQUIRE(src.ok());
  const WorldPose a = forward_kinematics(src->motion, 29), b = forward_kinematics(fbx->motion, 29);
  for (int j = 0; j < src->motion.joint_count(); ++j)
    CHECK((a.positions[j] -
           b.positions[fbx->motion.skeleton().find(src->motion.skeleton().joints[j].name)])
              .norm() < 0.01);

  // A BVH to glTF.
  r = test::run_manimo("convert " + q(test::source_dir() + "/assets/demo/walk/walk_catwalk_1.bvh") +
                       " " + q(dir + "/walk.glb"));
  REQUIRE_MESSAGE(r.exit_code == 0, r.err);
  auto glb = read_clip_file(dir + "/walk.glb");
  REQUIRE(glb.ok());
  CHECK(glb->motion.frame_count == src->motion.frame_count);
}

TEST_CASE("build takes Z-up clips (detected or with --up z) and synth writes Z-up BVH and glTF") {
  const std::string dir = test::temp_dir("cli_interop_build");
  const std::string walk_dir = test::source_dir() + "/assets/demo/walk";
  const Eigen::Matrix3d z_up =
      Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()).toRotationMatrix();
  fs::create_directories(dir + "/zup");
  int n = 0;
  for (const auto& e : fs::directory_iterator(walk_dir)) {
    if (e.path().extension() != ".bvh") continue;
    auto r = read_bvh(e.path().string());
    REQUIRE(r.ok());
    REQUIRE(write_bvh(dir + "/zup/" + e.path().filename().string(), restyled(r->motion, z_up, 1.0))
                .ok());
    ++n;
  }
  REQUIRE(n >= 3);
  auto r =
      test::run_manimo("build " + q(dir + "/zup") + " -o " + q(dir + "/z.space") + " --samples 0");
  REQUIRE_MESSAGE(r.exit_code == 0, r.err);
  CHECK(r.err.find("build: note: " + dir + "/zup/") != std::string::npos);
  CHECK(r.err.find(": Z-up, cm (detected: body ") != std::string::npos);
  auto with_flag = test::run_manimo("build " + q(dir + "/zup") + " -o " + q(dir + "/z2.space") +
                                    " --samples 0 --up z --unit cm");
  REQUIRE_MESSAGE(with_flag.exit_code == 0, with_flag.err);
  CHECK(with_flag.err.find("(as given); converted to Y-up, cm") != std::string::npos);

  r = test::run_manimo("synth " + q(dir + "/z.space") + " --at 0,0 -o " + q(dir + "/out.bvh"));
  REQUIRE_MESSAGE(r.exit_code == 0, r.err);
  auto out = read_bvh(dir + "/out.bvh");
  REQUIRE(out.ok());
  // Written Z-up, like its sources: the hips stand ~88 cm up the Z axis, not the Y axis.
  const WorldPose p = forward_kinematics(out->motion, 0);
  const int hips = out->motion.skeleton().find("Hips"), head = out->motion.skeleton().find("Head");
  CHECK(p.positions[hips].z() == doctest::Approx(88).epsilon(0.05));
  CHECK(p.positions[head].z() > p.positions[hips].z() + 30);
  CHECK((out->motion.skeleton().joints[hips].offset - out->motion.translation(0, hips)).norm() <
        1e-9);

  r = test::run_manimo("synth " + q(dir + "/z.space") + " --at 0,0 -o " + q(dir + "/out.glb"));
  REQUIRE_MESSAGE(r.exit_code == 0, r.err);
  auto glb = read_clip_file(dir + "/out.glb");
  REQUIRE_MESSAGE(glb.ok(), glb.error());
  auto internal = read_clip_file(dir + "/out.bvh");
  REQUIRE(internal.ok());
  const WorldPose g = forward_kinematics(glb->motion, 0),
                  i = forward_kinematics(internal->motion, 0);
  for (int j = 0; j < internal->motion.joint_count(); ++j)
    CHECK((g.positions[j] - i.positions[j]).norm() < 1e-3);

  r = test::run_manimo("synth " + q(dir + "/z.space") + " --at 0,0 -o " + q(dir + "/out.fbx"));
  CHECK(r.exit_code == 1);
  CHECK(r.err ==
        dir + "/out.fbx: cannot write '.fbx' files (Manimo writes .bvh, .glb and .gltf)\n");
}
