#include "core/bvh/gltf_write.h"

#include <tiny_gltf.h>

#include <cctype>
#include <cstring>
#include <filesystem>
#include <sstream>

#include "core/base/atomic_file.h"
#include "core/bvh/bvh.h"
#include "core/motion/kinematics.h"

namespace manimo {

namespace {

constexpr double kMetresPerCentimetre = 0.01;

std::string lower_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

// Appends floats to the one buffer and returns the accessor of `count` elements.
int add_accessor(tinygltf::Model& model, const std::vector<float>& values, int type, int count,
                 bool with_bounds) {
  tinygltf::Buffer& buffer = model.buffers[0];
  while (buffer.data.size() % 4) buffer.data.push_back(0);
  const size_t start = buffer.data.size();
  buffer.data.resize(start + values.size() * sizeof(float));
  std::memcpy(buffer.data.data() + start, values.data(), values.size() * sizeof(float));
  tinygltf::BufferView view;
  view.buffer = 0;
  view.byteOffset = start;
  view.byteLength = values.size() * sizeof(float);
  model.bufferViews.push_back(view);
  tinygltf::Accessor acc;
  acc.bufferView = static_cast<int>(model.bufferViews.size()) - 1;
  acc.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
  acc.count = static_cast<size_t>(count);
  acc.type = type;
  if (with_bounds) {  // required for animation inputs (scalar, ascending)
    acc.minValues = {values.empty() ? 0.0 : values.front()};
    acc.maxValues = {values.empty() ? 0.0 : values.back()};
  }
  model.accessors.push_back(acc);
  return static_cast<int>(model.accessors.size()) - 1;
}

}  // namespace

bool has_gltf_extension(const std::string& path) {
  const std::string ext = lower_extension(path);
  return ext == ".glb" || ext == ".gltf";
}

Status write_gltf(const std::string& path, const Motion& motion) {
  try {
    const std::string ext = lower_extension(path);
    if (ext != ".glb" && ext != ".gltf")
      return Error{path + ": cannot write: glTF files end in .glb or .gltf"};
    if (Status writable = validate_bvh_motion(motion); !writable)
      return Error{path + ": cannot write: " + writable.error()};
    const Skeleton& sk = motion.skeleton();
    const int n = sk.joint_count();

    tinygltf::Model model;
    model.asset.version = "2.0";
    model.asset.generator = "Manimo";
    model.buffers.emplace_back();
    model.scenes.emplace_back();
    model.defaultScene = 0;

    // Joint nodes first (node j = joint j), then End Sites.
    model.nodes.resize(static_cast<size_t>(n));
    std::vector<int> end_node(n, -1);
    for (int j = 0; j < n; ++j) {
      const Joint& joint = sk.joints[j];
      tinygltf::Node& node = model.nodes[j];
      node.name = joint.name;
      const Eigen::Vector3d t = kMetresPerCentimetre * joint.offset;
      node.translation = {t.x(), t.y(), t.z()};
      if (joint.parent < 0)
        model.scenes[0].nodes.push_back(j);
      else
        model.nodes[joint.parent].children.push_back(j);
    }
    for (int j = 0; j < n; ++j) {
      const Joint& joint = sk.joints[j];
      if (!joint.has_end_site) continue;
      tinygltf::Node end;
      end.name = joint.name + "_end";
      const Eigen::Vector3d t = kMetresPerCentimetre * joint.end_site_offset;
      end.translation = {t.x(), t.y(), t.z()};
      end_node[j] = static_cast<int>(model.nodes.size());
      model.nodes.push_back(end);
      model.nodes[j].children.push_back(end_node[j]);
    }

    // The skin: every node, with inverse bind matrices of the rest pose (pure translations).
    const Motion rest = make_rest_motion(sk, 1, motion.frame_time_s);
    const WorldPose rest_pose = forward_kinematics(rest, 0);
    tinygltf::Skin skin;
    skin.name = "skeleton";
    std::vector<float> inverse_bind;
    auto add_bind = [&](const Eigen::Vector3d& world_cm) {
      const Eigen::Vector3d p = kMetresPerCentimetre * world_cm;
      const float m[16] = {
          1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, float(-p.x()), float(-p.y()), float(-p.z()), 1};
      inverse_bind.insert(inverse_bind.end(), m, m + 16);
    };
    for (int j = 0; j < n; ++j) {
      skin.joints.push_back(j);
      add_bind(rest_pose.positions[j]);
    }
    for (int j = 0; j < n; ++j)
      if (end_node[j] >= 0) {
        skin.joints.push_back(end_node[j]);
        add_bind(rest_pose.end_sites[j]);
      }
    if (sk.joints.size() > 0 && sk.joints[0].parent < 0) skin.skeleton = 0;
    skin.inverseBindMatrices = add_accessor(model, inverse_bind, TINYGLTF_TYPE_MAT4,
                                            static_cast<int>(skin.joints.size()), false);
    model.skins.push_back(skin);

    if (motion.frame_count > 0) {
      std::vector<float> times(static_cast<size_t>(motion.frame_count));
      for (int f = 0; f < motion.frame_count; ++f)
        times[f] = static_cast<float>(f * motion.frame_time_s);
      const int input = add_accessor(model, times, TINYGLTF_TYPE_SCALAR, motion.frame_count, true);
      tinygltf::Animation anim;
      anim.name = "manimo";
      // One linearly interpolated sampler per joint and path, keyed at `input`'s times.
      auto add_channel = [&](int node, const std::vector<float>& values, int type,
                             const char* path) {
        tinygltf::AnimationSampler sampler;
        sampler.input = input;
        sampler.output = add_accessor(model, values, type, motion.frame_count, false);
        sampler.interpolation = "LINEAR";
        anim.samplers.push_back(sampler);
        tinygltf::AnimationChannel channel;
        channel.sampler = static_cast<int>(anim.samplers.size()) - 1;
        channel.target_node = node;
        channel.target_path = path;
        anim.channels.push_back(channel);
      };
      for (int j = 0; j < n; ++j) {
        const Joint& joint = sk.joints[j];
        std::vector<float> q;
        q.reserve(static_cast<size_t>(motion.frame_count) * 4);
        Eigen::Quaterniond previous = Eigen::Quaterniond::Identity();
        for (int f = 0; f < motion.frame_count; ++f) {
          Eigen::Quaterniond r = motion.rotation(f, j).normalized();
          if (previous.dot(r) < 0) r.coeffs() = -r.coeffs();  // shortest path between keys
          previous = r;
          q.insert(q.end(), {float(r.x()), float(r.y()), float(r.z()), float(r.w())});
        }
        add_channel(j, q, TINYGLTF_TYPE_VEC4, "rotation");
        if (!joint.has_position_channels()) continue;
        std::vector<float> t;
        t.reserve(static_cast<size_t>(motion.frame_count) * 3);
        for (int f = 0; f < motion.frame_count; ++f) {
          const Eigen::Vector3d p = kMetresPerCentimetre * motion.translation(f, j);
          t.insert(t.end(), {float(p.x()), float(p.y()), float(p.z())});
        }
        add_channel(j, t, TINYGLTF_TYPE_VEC3, "translation");
      }
      model.animations.push_back(anim);
    }

    tinygltf::TinyGLTF writer;
    std::ostringstream stream;
    if (!writer.WriteGltfSceneToStream(&model, stream, ext == ".gltf", ext == ".glb"))
      return Error{path + ": cannot write: the glTF writer failed"};
    return write_file_atomically(path, stream.str());
  } catch (const std::exception& e) {
    return Error{path + ": cannot write: " + e.what()};
  }
}

}  // namespace manimo
