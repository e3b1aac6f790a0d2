// Reading and writing clips in every format through core/bvh/clip_file.h: several ROOT
// hierarchies, glTF round trips, unevenly spaced keys, conventions and errors.
#include <doctest/doctest.h>
#include <tiny_gltf.h>

#include <cmath>
#include <filesystem>
#include <sstream>

#include "bvh_small_fixture.h"
#include "core/base/atomic_file.h"
#include "core/bvh/bvh.h"
#include "core/bvh/clip_file.h"
#include "core/motion/kinematics.h"
#include "test_support.h"

using namespace manimo;

namespace {

std::string write_temp(const std::string& dir, const std::string& name, const std::string& text) {
  const std::string path = dir + "/" + name;
  REQUIRE(write_file_atomically(path, text).ok());
  return path;
}

double worst_by_name(const Motion& a, const Motion& b) {
  REQUIRE(a.frame_count == b.frame_count);
  double worst = 0;
  for (int f = 0; f < a.frame_count; ++f) {
    const WorldPose pa = forward_kinematics(a, f), pb = forward_kinematics(b, f);
    for (int j = 0; j < a.joint_count(); ++j) {
      const int k = b.skeleton().find(a.skeleton().joints[j].name);
      REQUIRE_MESSAGE(k >= 0, a.skeleton().joints[j].name);
      worst = std::max(worst, (pa.positions[j] - pb.positions[k]).norm());
    }
  }
  return worst;
}

}  // namespace

TEST_CASE("a BVH file with two ROOT hierarchies keeps both, or gives the animated one") {
  const std::string dir = test::temp_dir("clip_file_roots");
  const std::string path = write_temp(dir, "two.bvh", test::kTwoRoots);
  auto all = read_clip_file(path);
  REQUIRE_MESSAGE(all.ok(), all.error());
  CHECK(all->hierarchies == 2);
  CHECK(all->motion.joint_count() == 3);
  CHECK(all->motion.skeleton().joints[2].parent == -1);
  REQUIRE(all->notes.size() == 1);
  CHECK(all->notes[0] == path + ": 2 hierarchies, all kept");

  // Written back: both ROOTs, same motion.
  const std::string out = dir + "/out.bvh";
  REQUIRE(write_clip_file(out, all->motion).ok());
  auto text = read_file(out);
  REQUIRE(text.ok());
  CHECK(text->find("ROOT Hips") != std::string::npos);
  CHECK(text->find("ROOT Prop") != std::string::npos);
  auto back = read_bvh(out);
  REQUIRE_MESSAGE(back.ok(), back.error());
  CHECK(worst_by_name(all->motion, back->motion) < 1e-9);

  auto one = read_clip_file(path, {}, true);
  REQUIRE(one.ok());
  CHECK(one->motion.joint_count() == 2);
  CHECK(one->motion.skeleton().joints[0].name == "Hips");
  REQUIRE(one->notes.size() == 1);
  CHECK(one->notes[0] ==
        path + ": 2 hierarchies; using 'Hips' (the animated one), ignoring 'Prop'");
}

TEST_CASE("glTF written by Manimo reads back with the same world positions and End Sites") {
  const std::string dir = test::temp_dir("clip_file_gltf");
  auto src = read_clip_file(test::source_dir() + "/assets/demo/walk/walk_catwalk_1.bvh");
  REQUIRE(src.ok());
  CHECK(src->notes.empty());  // Y-up cm: nothing to convert, nothing to say
  for (const char* name : {"walk.glb", "walk.gltf"}) {
    CAPTURE(name);
    const std::string path = dir + "/" + name;
    REQUIRE(write_clip_file(path, src->motion).ok());
    auto back = read_clip_file(path);
    REQUIRE_MESSAGE(back.ok(), back.error());
    // glTF is metres: detected and converted, and said so.
    CHECK(back->source == ClipConvention{UpAxis::Y, LengthUnit::Metre});
    REQUIRE(back->notes.size() == 1);
    CHECK(back->notes[0].find("Y-up, m (detected: body 1.7 m tall); converted to Y-up, cm") !=
          std::string::npos);
    CHECK(back->motion.frame_count == src->motion.frame_count);
    CHECK(back->motion.frame_time_s == src->motion.frame_time_s);
    CHECK(worst_by_name(src->motion, back->motion) < 1e-4);  // 32-bit floats in the file
    const int head = back->motion.skeleton().find("Head");
    REQUIRE(head >= 0);
    CHECK(back->motion.skeleton().joints[head].has_end_site);
    CHECK(back->motion.skeleton().joint_count() == src->motion.skeleton().joint_count());
  }
  CHECK(write_clip_file(dir + "/walk.fbx", src->motion).error() ==
        dir + "/walk.fbx: cannot write '.fbx' files (Manimo writes .bvh, .glb and .gltf)");
}

TEST_CASE("unevenly spaced keys are resampled at the median spacing") {
  // One node, translation keys at 0, 0.1, 0.15, 0.3 s: spacing 0.1, 0.05, 0.15 (median 0.1).
  tinygltf::Model model;
  model.asset.version = "2.0";
  model.scenes.emplace_back();
  model.scenes[0].nodes = {0};
  model.nodes.emplace_back();
  model.nodes[0].name = "Hips";
  const std::vector<float> times = {0.0f, 0.1f, 0.15f, 0.3f};
  const std::vector<float> xyz = {0, 1, 0, 10, 1, 0, 15, 1, 0, 30, 1, 0};
  tinygltf::Buffer buffer;
  buffer.data.resize((times.size() + xyz.size()) * 4);
  std::memcpy(buffer.data.data(), times.data(), times.size() * 4);
  std::memcpy(buffer.data.data() + times.size() * 4, xyz.data(), xyz.size() * 4);
  model.buffers.push_back(buffer);
  for (int i = 0; i < 2; ++i) {
    tinygltf::BufferView v;
    v.buffer = 0;
    v.byteOffset = i == 0 ? 0 : times.size() * 4;
    v.byteLength = (i == 0 ? times.size() : xyz.size()) * 4;
    model.bufferViews.push_back(v);
    tinygltf::Accessor a;
    a.bufferView = i;
    a.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
    a.count = times.size();
    a.type = i == 0 ? TINYGLTF_TYPE_SCALAR : TINYGLTF_TYPE_VEC3;
    if (i == 0) {
      a.minValues = {0.0};
      a.maxValues = {0.3};
    }
    model.accessors.push_back(a);
  }
  tinygltf::Animation anim;
  tinygltf::AnimationSampler s;
  s.input = 0;
  s.output = 1;
  s.interpolation = "LINEAR";
  anim.samplers.push_back(s);
  tinygltf::AnimationChannel c;
  c.sampler = 0;
  c.target_node = 0;
  c.target_path = "translation";
  anim.channels.push_back(c);
  model.animations.push_back(anim);
  std::ostringstream stream;
  tinygltf::TinyGLTF writer;
  REQUIRE(writer.WriteGltfSceneToStream(&model, stream, false, true));
  const std::string dir = test::temp_dir("clip_file_uneven");
  const std::string path = write_temp(dir, "uneven.glb", stream.str());

  // --unit cm: the 30-unit path is no body; keep the numbers as they are.
  auto r = read_clip_file(path, {std::nullopt, LengthUnit::Centimetre});
  REQUIRE_MESSAGE(r.ok(), r.error());
  REQUIRE(r->warnings.size() == 1);
  CHECK(r->warnings[0] ==
        path + ": animation keys are unevenly spaced; resampled to 4 frames at 10.000000 fps");
  CHECK(r->motion.frame_count == 4);
  CHECK(r->motion.frame_time_s == doctest::Approx(0.1));
  const double expected_x[] = {0, 10, 20, 30};  // 0.2 s lies between the keys at 0.15 and 0.3
  for (int f = 0; f < 4; ++f)
    CHECK(r->motion.translation(f, 0).x() == doctest::Approx(expected_x[f]).epsilon(1e-6));
}

TEST_CASE("clip reading errors name the file and the cause") {
  const std::string dir = test::temp_dir("clip_file_errors");
  const std::string txt = write_temp(dir, "notes.txt", "hello");
  CHECK(read_clip_file(txt).error() ==
        txt + ": unknown clip format '.txt' (Manimo reads .bvh, .fbx, .gltf, .glb and .dae)");
  CHECK(read_clip_file(dir + "/absent.fbx").error() == dir + "/absent.fbx: no such file");
  const std::string bad = write_temp(dir, "bad.glb", "not a glTF file at all");
  const std::string e = read_clip_file(bad).error();
  CHECK(e.rfind(bad + ": cannot read: ", 0) == 0);
  CHECK(e.find('\n') == std::string::npos);
}

TEST_CASE("an explicit convention overrides detection") {
  const std::string path = test::source_dir() + "/assets/demo/walk/walk_catwalk_1.bvh";
  auto as_z = read_clip_file(path, {UpAxis::Z, std::nullopt});
  REQUIRE(as_z.ok());
  CHECK(as_z->source == ClipConvention{UpAxis::Z, LengthUnit::Centimetre});
  REQUIRE(as_z->notes.size() == 1);
  CHECK(as_z->notes[0] == path + ": Z-up, cm (as given); converted to Y-up, cm");
  // Written in the source's convention, the file is the source again.
  const std::string out = test::temp_dir("clip_file_override") + "/back.bvh";
  REQUIRE(write_clip_file(out, as_z->motion, as_z->source).ok());
  auto back = read_bvh(out);
  auto src = read_bvh(path);
  REQUIRE(back.ok());
  CHECK(worst_by_name(src->motion, back->motion) < 1e-9);
}
