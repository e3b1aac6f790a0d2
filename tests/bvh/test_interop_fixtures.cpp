// Blender-made FBX, glTF, Collada and Z-up metre BVH copies of a demo walk (committed,
// tests/fixtures/interop/README.md) read back onto the BVH source.
#include <doctest/doctest.h>

#include "core/bvh/clip_file.h"
#include "core/motion/kinematics.h"
#include "test_support.h"

using namespace manimo;

TEST_CASE(
    "Blender's FBX, glTF, Collada and Z-up BVH copies read within 0.01 cm of the source, on its "
    "rest pose") {
  auto src = read_clip_file(test::source_dir() + "/assets/demo/walk/walk_catwalk_1.bvh");
  REQUIRE(src.ok());
  struct Case {
    const char* file;
    ClipConvention convention;  // what the file is, as detected
  };
  const Case cases[] = {{"walk_catwalk_1.fbx", {UpAxis::Y, LengthUnit::Centimetre}},
                        {"walk_catwalk_1.glb", {UpAxis::Y, LengthUnit::Metre}},
                        {"walk_catwalk_1.dae", {UpAxis::Y, LengthUnit::Metre}},
                        {"walk_catwalk_1_zup_m.bvh", {UpAxis::Z, LengthUnit::Metre}}};
  for (const Case& c : cases) {
    CAPTURE(c.file);
    auto r = read_clip_file(test::fixture(std::string("interop/") + c.file));
    REQUIRE_MESSAGE(r.ok(), r.error());
    CHECK(r->source == c.convention);
    CHECK(r->motion.frame_count == 30);
    CHECK(r->motion.fps() == doctest::Approx(60).epsilon(1e-4));
    CHECK(r->motion.joint_count() == src->motion.joint_count());
    double worst = 0;
    for (int f = 0; f < r->motion.frame_count; ++f) {
      const WorldPose a = forward_kinematics(src->motion, f), b = forward_kinematics(r->motion, f);
      for (int j = 0; j < src->motion.joint_count(); ++j) {
        const int k = r->motion.skeleton().find(src->motion.skeleton().joints[j].name);
        REQUIRE(k >= 0);
        worst = std::max(worst, (a.positions[j] - b.positions[k]).norm());
      }
    }
    MESSAGE(std::string(c.file) << ": worst world joint distance " << worst << " cm");
    CHECK(worst < 0.01);
    // The same rest pose as the BVH (the bind pose, identity rotations in world axes), so the
    // local rotations, Manimo's features, are the BVH's too, not only the world positions.
    double angle = 0, offset = 0;
    for (int j = 0; j < src->motion.joint_count(); ++j) {
      const int k = r->motion.skeleton().find(src->motion.skeleton().joints[j].name);
      offset = std::max(
          offset,
          (src->motion.skeleton().joints[j].offset - r->motion.skeleton().joints[k].offset).norm());
      for (int f = 0; f < r->motion.frame_count; ++f)
        angle =
            std::max(angle, src->motion.rotation(f, j).angularDistance(r->motion.rotation(f, k)));
    }
    MESSAGE(std::string(c.file) << ": worst local rotation " << angle << " rad, OFFSET " << offset
                                << " cm");
    CHECK(angle < 1e-5);
    CHECK(offset < 1e-3);
  }
}
