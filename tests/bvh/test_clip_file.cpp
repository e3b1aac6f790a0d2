// Reading and writing clips in every format through core/bvh/clip_file.h: several ROOT
// hierarchies, glTF round trips, the bind pose as the rest, unevenly spaced keys, conventions
// and errors.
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

TEST_CASE("a skinned glTF's bind pose is the rest: its nodes in another pose change nothing") {
  // A BVH-style truth: Hips at 1 m, Spine 0.5 m above it, local rotations L[f][j] in world
  // axes. The file's bones have rolls R[j] in their rest (bind) pose, and its nodes' own
  // transforms hold frame 0's pose, not the rest (as Blender's FBX bone nodes do): only the
  // inverse bind matrices tell the rest.
  using Eigen::AngleAxisd;
  using Eigen::Quaterniond;
  using Eigen::Vector3d;
  const Quaterniond roll[2] = {Quaterniond(AngleAxisd(M_PI / 2, Vector3d::UnitZ())),
                               Quaterniond(AngleAxisd(0.7, Vector3d(1, 2, 3).normalized()))};
  const Quaterniond local[2][2] = {{Quaterniond(AngleAxisd(0.3, Vector3d::UnitY())),
                                    Quaterniond(AngleAxisd(0.4, Vector3d::UnitZ()))},
                                   {Quaterniond(AngleAxisd(0.5, Vector3d::UnitX())),
                                    Quaterniond(AngleAxisd(-0.2, Vector3d(1, 1, 0).normalized()))}};
  const Vector3d hips_at[2] = {{0, 1, 0}, {0.1, 1, 0.05}}, spine_offset(0, 0.5, 0);
  const Vector3d rest_at[2] = {{0, 1, 0}, {0, 1.5, 0}};

  // Node transforms (glTF's local TRS) per frame: hips = W_h R_h; spine on the hips node.
  std::vector<float> times = {0.0f, 1.0f / 30}, hips_t, hips_r, spine_t, spine_r;
  auto push = [](std::vector<float>& v, const Quaterniond& q) {
    v.insert(v.end(), {float(q.x()), float(q.y()), float(q.z()), float(q.w())});
  };
  auto push3 = [](std::vector<float>& v, const Vector3d& t) {
    v.insert(v.end(), {float(t.x()), float(t.y()), float(t.z())});
  };
  for (int f = 0; f < 2; ++f) {
    push3(hips_t, hips_at[f]);
    push(hips_r, local[f][0] * roll[0]);
    push3(spine_t, roll[0].conjugate() * spine_offset);
    push(spine_r, roll[0].conjugate() * local[f][1] * roll[1]);
  }
  std::vector<float> ibm;  // column-major 4x4, the inverse of each bone's rest world matrix
  for (int j = 0; j < 2; ++j) {
    Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
    m.topLeftCorner<3, 3>() = roll[j].toRotationMatrix();
    m.topRightCorner<3, 1>() = rest_at[j];
    const Eigen::Matrix4d inv = m.inverse();
    for (int k = 0; k < 16; ++k) ibm.push_back(float(inv(k % 4, k / 4)));
  }
  // A triangle: vertex 0 bound to Hips, 1 and 2 to Spine.
  const std::vector<float> positions = {0, 1, 0, 0.1f, 1.5f, 0, 0, 1.5f, 0.1f};
  const std::vector<float> weights = {1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0};
  const std::vector<unsigned short> joint_ids = {0, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0};

  tinygltf::Model model;
  model.asset.version = "2.0";
  model.buffers.emplace_back();
  auto add = [&](const void* data, size_t bytes, int component, int type, size_t count) {
    std::vector<unsigned char>& b = model.buffers[0].data;
    while (b.size() % 4) b.push_back(0);
    tinygltf::BufferView v;
    v.buffer = 0;
    v.byteOffset = b.size();
    v.byteLength = bytes;
    const auto* p = static_cast<const unsigned char*>(data);
    b.insert(b.end(), p, p + bytes);
    model.bufferViews.push_back(v);
    tinygltf::Accessor a;
    a.bufferView = static_cast<int>(model.bufferViews.size()) - 1;
    a.componentType = component;
    a.type = type;
    a.count = count;
    model.accessors.push_back(a);
    return static_cast<int>(model.accessors.size()) - 1;
  };
  const int kFloat = TINYGLTF_COMPONENT_TYPE_FLOAT;
  const int time_acc = add(times.data(), 8, kFloat, TINYGLTF_TYPE_SCALAR, 2);
  model.accessors[time_acc].minValues = {0.0};
  model.accessors[time_acc].maxValues = {1.0 / 30};
  const int track[4] = {add(hips_t.data(), 24, kFloat, TINYGLTF_TYPE_VEC3, 2),
                        add(hips_r.data(), 32, kFloat, TINYGLTF_TYPE_VEC4, 2),
                        add(spine_t.data(), 24, kFloat, TINYGLTF_TYPE_VEC3, 2),
                        add(spine_r.data(), 32, kFloat, TINYGLTF_TYPE_VEC4, 2)};
  const int pos_acc = add(positions.data(), 36, kFloat, TINYGLTF_TYPE_VEC3, 3);
  model.accessors[pos_acc].minValues = {0, 1, 0};
  model.accessors[pos_acc].maxValues = {0.1, 1.5, 0.1};
  const int weight_acc = add(weights.data(), 48, kFloat, TINYGLTF_TYPE_VEC4, 3);
  const int joint_acc =
      add(joint_ids.data(), 24, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT, TINYGLTF_TYPE_VEC4, 3);
  const int ibm_acc = add(ibm.data(), 128, kFloat, TINYGLTF_TYPE_MAT4, 2);
  model.buffers[0].data.resize((model.buffers[0].data.size() + 3) / 4 * 4);

  tinygltf::Primitive prim;
  prim.attributes = {{"POSITION", pos_acc}, {"WEIGHTS_0", weight_acc}, {"JOINTS_0", joint_acc}};
  prim.mode = TINYGLTF_MODE_TRIANGLES;
  model.meshes.emplace_back();
  model.meshes[0].primitives.push_back(prim);
  model.nodes.resize(3);
  model.nodes[0].name = "Hips";
  model.nodes[0].children = {1};
  model.nodes[1].name = "Spine";
  model.nodes[2].name = "Body";
  model.nodes[2].mesh = 0;
  model.nodes[2].skin = 0;
  // The nodes' own transforms: frame 0's pose.
  for (int j = 0; j < 2; ++j) {
    const std::vector<float>& t = j == 0 ? hips_t : spine_t;
    const std::vector<float>& r = j == 0 ? hips_r : spine_r;
    model.nodes[j].translation = {t[0], t[1], t[2]};
    model.nodes[j].rotation = {r[0], r[1], r[2], r[3]};
  }
  model.skins.emplace_back();
  model.skins[0].joints = {0, 1};
  model.skins[0].skeleton = 0;
  model.skins[0].inverseBindMatrices = ibm_acc;
  model.scenes.emplace_back();
  model.scenes[0].nodes = {0, 2};
  model.defaultScene = 0;
  tinygltf::Animation anim;
  const char* paths[4] = {"translation", "rotation", "translation", "rotation"};
  for (int i = 0; i < 4; ++i) {
    tinygltf::AnimationSampler s;
    s.input = time_acc;
    s.output = track[i];
    s.interpolation = "LINEAR";
    anim.samplers.push_back(s);
    tinygltf::AnimationChannel c;
    c.sampler = i;
    c.target_node = i / 2;
    c.target_path = paths[i];
    anim.channels.push_back(c);
  }
  model.animations.push_back(anim);
  std::ostringstream stream;
  tinygltf::TinyGLTF writer;
  REQUIRE(writer.WriteGltfSceneToStream(&model, stream, false, true));
  const std::string dir = test::temp_dir("clip_file_bind_pose");
  const std::string path = write_temp(dir, "skinned.glb", stream.str());

  auto r = read_clip_file(path, {UpAxis::Y, LengthUnit::Metre});
  REQUIRE_MESSAGE(r.ok(), r.error());
  const Motion& m = r->motion;
  REQUIRE(m.joint_count() == 2);
  REQUIRE(m.frame_count == 2);
  CHECK(r->warnings.empty());
  CHECK((m.skeleton().joints[0].offset - Vector3d(0, 100, 0)).norm() < 1e-4);
  CHECK((m.skeleton().joints[1].offset - Vector3d(0, 50, 0)).norm() < 1e-4);
  for (int f = 0; f < 2; ++f) {
    CAPTURE(f);
    CHECK(m.rotation(f, 0).angularDistance(local[f][0]) < 1e-6);
    CHECK(m.rotation(f, 1).angularDistance(local[f][1]) < 1e-6);
    CHECK((m.translation(f, 0) - 100 * hips_at[f]).norm() < 1e-4);
    const WorldPose pose = forward_kinematics(m, f);
    const Vector3d spine = 100 * (hips_at[f] + local[f][0] * spine_offset);
    CHECK((pose.positions[1] - spine).norm() < 1e-4);
  }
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
