#include "core/bvh/scene_read.h"

#include <assimp/config.h>
#include <assimp/scene.h>

#include <algorithm>
#include <assimp/Importer.hpp>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>
#include <unordered_map>

namespace manimo {

namespace {

using Matrix4 = Eigen::Matrix4d;

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

Matrix4 to_eigen(const aiMatrix4x4& m) {
  Matrix4 e;
  e << m.a1, m.a2, m.a3, m.a4, m.b1, m.b2, m.b3, m.b4, m.c1, m.c2, m.c3, m.c4, m.d1, m.d2, m.d3,
      m.d4;
  return e;
}

Matrix4 compose(const Eigen::Vector3d& t, const Eigen::Quaterniond& r, const Eigen::Vector3d& s) {
  Matrix4 m = Matrix4::Identity();
  m.topLeftCorner<3, 3>() = r.toRotationMatrix() * s.asDiagonal();
  m.topRightCorner<3, 1>() = t;
  return m;
}

// The rotation of a (uniformly or mildly non-uniformly) scaled matrix: columns normalised,
// then the nearest rotation through the quaternion.
Eigen::Quaterniond rotation_of(const Matrix4& m) {
  Eigen::Matrix3d r = m.topLeftCorner<3, 3>();
  for (int c = 0; c < 3; ++c) r.col(c).normalize();
  return Eigen::Quaterniond(r).normalized();
}

bool is_end_name(const std::string& name) {
  const std::string l = lower(name);
  return l.size() > 4 && l.compare(l.size() - 4, 4, "_end") == 0;
}

// One animated node's keys, evaluated at any time (clamped at both ends).
struct Track {
  const aiNodeAnim* anim = nullptr;

  static double alpha(double t, double t0, double t1) {
    return t1 > t0 ? std::clamp((t - t0) / (t1 - t0), 0.0, 1.0) : 0.0;
  }
  template <class Key>
  static size_t segment(const Key* keys, unsigned n, double t) {
    // The last key at or before t (0 when t precedes all keys).
    const Key* it =
        std::upper_bound(keys, keys + n, t, [](double v, const Key& k) { return v < k.mTime; });
    return it == keys ? 0 : static_cast<size_t>(it - keys - 1);
  }
  // Linear interpolation of vector keys (positions or scales) at t; false without keys.
  static bool vector_at(const aiVectorKey* k, unsigned n, double t, Eigen::Vector3d& out) {
    if (n == 0) return false;
    const size_t i = segment(k, n, t);
    const aiVector3D& a = k[i].mValue;
    if (i + 1 >= n || t <= k[i].mTime) {
      out = {a.x, a.y, a.z};
      return true;
    }
    const aiVector3D& b = k[i + 1].mValue;
    const double w = alpha(t, k[i].mTime, k[i + 1].mTime);
    out = (1 - w) * Eigen::Vector3d(a.x, a.y, a.z) + w * Eigen::Vector3d(b.x, b.y, b.z);
    return true;
  }
  bool position(double t, Eigen::Vector3d& out) const {
    return anim && vector_at(anim->mPositionKeys, anim->mNumPositionKeys, t, out);
  }
  bool rotation(double t, Eigen::Quaterniond& out) const {
    if (!anim || anim->mNumRotationKeys == 0) return false;
    const aiQuatKey* k = anim->mRotationKeys;
    const unsigned n = anim->mNumRotationKeys;
    const size_t i = segment(k, n, t);
    const aiQuaternion& a = k[i].mValue;
    const Eigen::Quaterniond qa(a.w, a.x, a.y, a.z);
    if (i + 1 >= n || t <= k[i].mTime) {
      out = qa.normalized();
      return true;
    }
    const aiQuaternion& b = k[i + 1].mValue;
    const Eigen::Quaterniond qb(b.w, b.x, b.y, b.z);
    out = qa.normalized().slerp(alpha(t, k[i].mTime, k[i + 1].mTime), qb.normalized());
    return true;
  }
  bool scaling(double t, Eigen::Vector3d& out) const {
    return anim && vector_at(anim->mScalingKeys, anim->mNumScalingKeys, t, out);
  }
};

struct SceneJoint {
  const aiNode* node = nullptr;
  int parent = -1;
  Track track;
  Eigen::Vector3d rest_t = Eigen::Vector3d::Zero();
  Eigen::Vector3d rest_s = Eigen::Vector3d::Ones();
  Eigen::Quaterniond rest_r = Eigen::Quaterniond::Identity();
};

void collect_key_times(const aiNodeAnim* a, std::vector<double>& times) {
  for (unsigned i = 0; i < a->mNumPositionKeys; ++i) times.push_back(a->mPositionKeys[i].mTime);
  for (unsigned i = 0; i < a->mNumRotationKeys; ++i) times.push_back(a->mRotationKeys[i].mTime);
  for (unsigned i = 0; i < a->mNumScalingKeys; ++i) times.push_back(a->mScalingKeys[i].mTime);
}

bool contains_named(const aiNode* node, const std::set<std::string>& names) {
  if (names.count(node->mName.C_Str())) return true;
  for (unsigned i = 0; i < node->mNumChildren; ++i)
    if (contains_named(node->mChildren[i], names)) return true;
  return false;
}

// Nodes of a joint subtree in depth-first order; childless mesh holders are left out.
void add_subtree(const aiNode* node, int parent, std::vector<SceneJoint>& out) {
  if (node->mNumMeshes > 0 && node->mNumChildren == 0) return;
  SceneJoint j;
  j.node = node;
  j.parent = parent;
  out.push_back(j);
  const int self = static_cast<int>(out.size()) - 1;
  for (unsigned i = 0; i < node->mNumChildren; ++i) add_subtree(node->mChildren[i], self, out);
}

template <class Key>
bool keys_constant(const Key* keys, unsigned n) {
  for (unsigned i = 1; i < n; ++i)
    if (!(keys[i].mValue == keys[0].mValue)) return false;
  return true;
}

// True when the node's animation (if any) holds it still.
bool never_moves(const aiNode* node,
                 const std::unordered_map<std::string, const aiNodeAnim*>& channel_of) {
  auto it = channel_of.find(node->mName.C_Str());
  if (it == channel_of.end()) return true;
  const aiNodeAnim* a = it->second;
  return keys_constant(a->mPositionKeys, a->mNumPositionKeys) &&
         keys_constant(a->mRotationKeys, a->mNumRotationKeys) &&
         keys_constant(a->mScalingKeys, a->mNumScalingKeys);
}

Matrix4 global_of(const aiNode* node) {
  Matrix4 m = Matrix4::Identity();
  for (const aiNode* n = node; n; n = n->mParent) m = to_eigen(n->mTransformation) * m;
  return m;
}

void find_mesh_holders(const aiNode* node, std::vector<const aiNode*>& holder) {
  for (unsigned i = 0; i < node->mNumMeshes; ++i)
    if (node->mMeshes[i] < holder.size() && !holder[node->mMeshes[i]])
      holder[node->mMeshes[i]] = node;
  for (unsigned i = 0; i < node->mNumChildren; ++i) find_mesh_holders(node->mChildren[i], holder);
}

// The bind pose: each skinned bone's world transform when the mesh was bound (the mesh
// holder's transform times the inverse of the bone's offset matrix), by node. The first mesh
// that binds a bone gives it.
std::unordered_map<const aiNode*, Matrix4> bind_pose(const aiScene* scene) {
  std::vector<const aiNode*> holder(scene->mNumMeshes, nullptr);
  find_mesh_holders(scene->mRootNode, holder);
  std::unordered_map<const aiNode*, Matrix4> bind;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const Matrix4 mesh_world = holder[m] ? global_of(holder[m]) : Matrix4::Identity();
    for (unsigned b = 0; b < scene->mMeshes[m]->mNumBones; ++b) {
      const aiBone* bone = scene->mMeshes[m]->mBones[b];
      const aiNode* node = scene->mRootNode->FindNode(bone->mName);
      const Matrix4 offset = to_eigen(bone->mOffsetMatrix);
      if (!node || bind.count(node) || !offset.allFinite() ||
          std::abs(offset.topLeftCorner<3, 3>().determinant()) < 1e-12)
        continue;
      const Matrix4 world = mesh_world * offset.inverse();
      if (world.allFinite()) bind[node] = world;
    }
  }
  return bind;
}

}  // namespace

bool has_scene_extension(const std::string& path) {
  const std::string ext = lower(std::filesystem::path(path).extension().string());
  return ext == ".fbx" || ext == ".gltf" || ext == ".glb" || ext == ".dae";
}

Result<BvhReadResult> read_scene_clip(const std::string& path) {
  try {
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec))
      return Error{path + ": is a directory, not a clip"};
    if (!std::filesystem::exists(path, ec)) return Error{path + ": no such file"};
    Assimp::Importer importer;
    importer.SetPropertyBool(AI_CONFIG_IMPORT_FBX_PRESERVE_PIVOTS, false);
    // Collada node names (what the tool showed), not ids prefixed with the armature's.
    importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_USE_COLLADA_NAMES, true);
    const aiScene* scene = importer.ReadFile(path, 0);
    if (!scene || !scene->mRootNode)
      return Error{path + ": cannot read: " + std::string(importer.GetErrorString())};

    BvhReadResult out;
    const aiAnimation* anim = scene->mNumAnimations > 0 ? scene->mAnimations[0] : nullptr;
    if (scene->mNumAnimations > 1)
      out.warnings.push_back(path + ": " + std::to_string(scene->mNumAnimations) +
                             " animations; using the first ('" + std::string(anim->mName.C_Str()) +
                             "')");
    std::set<std::string> named;
    std::unordered_map<std::string, const aiNodeAnim*> channel_of;
    if (anim)
      for (unsigned c = 0; c < anim->mNumChannels; ++c) {
        named.insert(anim->mChannels[c]->mNodeName.C_Str());
        channel_of[anim->mChannels[c]->mNodeName.C_Str()] = anim->mChannels[c];
      }
    for (unsigned m = 0; m < scene->mNumMeshes; ++m)
      for (unsigned b = 0; b < scene->mMeshes[m]->mNumBones; ++b)
        named.insert(scene->mMeshes[m]->mBones[b]->mName.C_Str());
    std::vector<const aiNode*> named_nodes;
    for (const std::string& n : named)
      if (const aiNode* node = scene->mRootNode->FindNode(n.c_str())) named_nodes.push_back(node);
    if (named_nodes.empty())
      return Error{path + ": no skeleton (no animated nodes and no mesh bones)"};

    // The deepest common ancestor of every named node.
    auto chain = [](const aiNode* n) {
      std::vector<const aiNode*> c;
      for (; n; n = n->mParent) c.push_back(n);
      std::reverse(c.begin(), c.end());
      return c;
    };
    std::vector<const aiNode*> common = chain(named_nodes[0]);
    for (const aiNode* n : named_nodes) {
      const std::vector<const aiNode*> c = chain(n);
      size_t k = 0;
      while (k < common.size() && k < c.size() && common[k] == c[k]) ++k;
      common.resize(k);
    }
    const aiNode* top = common.back();
    std::vector<const aiNode*> roots;
    if (named.count(top->mName.C_Str())) {
      roots.push_back(top);
    } else {
      for (unsigned i = 0; i < top->mNumChildren; ++i)
        if (contains_named(top->mChildren[i], named)) roots.push_back(top->mChildren[i]);
    }
    // A root that never moves and has one child (an armature object, a unit or axis node,
    // a static scene root) is folded into the nodes above, so every format of one clip
    // gives the same skeleton. Its fixed transform stays in the world positions.
    for (const aiNode*& r : roots)
      while (r->mNumChildren == 1 && never_moves(r, channel_of)) r = r->mChildren[0];
    std::vector<SceneJoint> joints;
    for (const aiNode* r : roots) add_subtree(r, -1, joints);

    // Leaf "_end" nodes without animation: End Sites of their parents.
    std::vector<char> is_end(joints.size(), 0);
    std::vector<int> child_count(joints.size(), 0);
    for (const SceneJoint& j : joints)
      if (j.parent >= 0) ++child_count[j.parent];
    for (size_t j = 0; j < joints.size(); ++j)
      if (joints[j].parent >= 0 && child_count[j] == 0 &&
          is_end_name(joints[j].node->mName.C_Str()) &&
          !channel_of.count(joints[j].node->mName.C_Str()))
        is_end[j] = 1;

    const int n = static_cast<int>(joints.size());
    for (SceneJoint& j : joints) {
      auto it = channel_of.find(j.node->mName.C_Str());
      if (it != channel_of.end()) j.track.anim = it->second;
      aiVector3D s, t;
      aiQuaternion r;
      j.node->mTransformation.Decompose(s, r, t);
      j.rest_t = {t.x, t.y, t.z};
      j.rest_s = {s.x, s.y, s.z};
      j.rest_r = Eigen::Quaterniond(r.w, r.x, r.y, r.z).normalized();
    }

    // Frame times.
    std::vector<double> times;
    if (anim)
      for (const SceneJoint& j : joints)
        if (j.track.anim) collect_key_times(j.track.anim, times);
    std::sort(times.begin(), times.end());
    times.erase(std::unique(times.begin(), times.end(),
                            [](double a, double b) {
                              return std::abs(a - b) <= 1e-9 * std::max(1.0, std::abs(a));
                            }),
                times.end());
    const double ticks = anim && anim->mTicksPerSecond > 0 ? anim->mTicksPerSecond : 25.0;
    std::vector<double> sample_times;  // in ticks
    double frame_time_s = 1.0 / 30.0;
    if (times.size() >= 2) {
      std::vector<double> steps;
      for (size_t i = 1; i < times.size(); ++i) steps.push_back(times[i] - times[i - 1]);
      std::vector<double> sorted = steps;
      std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
      const double step = sorted[sorted.size() / 2];
      bool even = true;
      for (double s : steps) even = even && std::abs(s - step) <= 1e-3 * step;
      const int count = static_cast<int>(std::lround((times.back() - times.front()) / step)) + 1;
      if (even) {
        sample_times = times;
      } else {
        for (int f = 0; f < count; ++f) sample_times.push_back(times.front() + f * step);
        out.warnings.push_back(path + ": animation keys are unevenly spaced; resampled to " +
                               std::to_string(count) + " frames at " +
                               std::to_string(ticks / step) + " fps");
      }
      frame_time_s = step / ticks;
      // Files store times in float; 1/30 s comes back as 0.0333333.
      const double fps = 1.0 / frame_time_s;
      if (std::abs(fps - std::round(fps)) < 1e-3 * fps) frame_time_s = 1.0 / std::round(fps);
    } else if (times.size() == 1) {
      sample_times = times;
    }

    // Nodes above each root, fixed.
    std::vector<Matrix4> above(joints.size(), Matrix4::Identity());
    for (size_t j = 0; j < joints.size(); ++j)
      if (joints[j].parent < 0 && joints[j].node->mParent)
        above[j] = global_of(joints[j].node->mParent);

    auto globals_at = [&](double t, std::vector<Matrix4>& g) {
      g.resize(joints.size());
      for (size_t j = 0; j < joints.size(); ++j) {
        const SceneJoint& sj = joints[j];
        Eigen::Vector3d tr = sj.rest_t, sc = sj.rest_s;
        Eigen::Quaterniond ro = sj.rest_r;
        sj.track.position(t, tr);
        sj.track.rotation(t, ro);
        sj.track.scaling(t, sc);
        const Matrix4 local = compose(tr, ro, sc);
        g[j] = (sj.parent < 0 ? above[j] : g[sj.parent]) * local;
      }
    };

    // The rest pose: the bind pose where a mesh is skinned to the joint, otherwise the
    // node's own transform on its parent's rest. FBX bone nodes hold the exporter's current
    // frame (Blender writes them so), glTF and Collada nodes usually the rest; the bind pose
    // is the rest in every format.
    const std::unordered_map<const aiNode*, Matrix4> bind = bind_pose(scene);
    std::vector<Matrix4> rest_g(joints.size());
    int bound = 0;
    for (size_t j = 0; j < joints.size(); ++j) {
      auto it = bind.find(joints[j].node);
      if (it != bind.end()) {
        rest_g[j] = it->second;
        ++bound;
      } else {
        const SceneJoint& sj = joints[j];
        rest_g[j] = (sj.parent < 0 ? above[j] : rest_g[sj.parent]) *
                    compose(sj.rest_t, sj.rest_r, sj.rest_s);
      }
    }
    if (bound == 0 && lower(std::filesystem::path(path).extension().string()) == ".fbx")
      out.warnings.push_back(path +
                             ": no bind pose (no mesh is skinned to the skeleton): the rest pose "
                             "is the bone nodes' transforms, which exporters such as Blender's "
                             "write at the current frame; joint rotations are measured from it");
    // Skeleton: world-aligned rest frames.
    std::vector<Eigen::Quaterniond> rest_rot(joints.size());
    for (size_t j = 0; j < joints.size(); ++j) rest_rot[j] = rotation_of(rest_g[j]);
    Motion& m = out.motion;
    Skeleton skel;  // built here, then shared by the motion
    std::vector<int> index(joints.size(), -1);
    for (int j = 0; j < n; ++j) {
      if (is_end[j]) continue;
      index[j] = skel.joint_count();
      Joint joint;
      joint.name = joints[j].node->mName.C_Str();
      if (joint.name.empty()) joint.name = "joint" + std::to_string(index[j]);
      joint.parent = joints[j].parent < 0 ? -1 : index[joints[j].parent];
      const Eigen::Vector3d p = rest_g[j].topRightCorner<3, 1>();
      joint.offset = joints[j].parent < 0
                         ? p
                         : Eigen::Vector3d(p - rest_g[joints[j].parent].topRightCorner<3, 1>());
      skel.joints.push_back(std::move(joint));
    }
    for (int j = 0; j < n; ++j) {
      if (!is_end[j]) continue;
      Joint& owner = skel.joints[index[joints[j].parent]];
      if (owner.has_end_site) continue;
      owner.has_end_site = true;
      owner.end_site_offset =
          rest_g[j].topRightCorner<3, 1>() - rest_g[joints[j].parent].topRightCorner<3, 1>();
    }
    // Duplicate names would break name lookups downstream.
    {
      std::set<std::string> seen;
      for (const Joint& j : skel.joints)
        if (!seen.insert(j.name).second)
          return Error{path + ": two joints are named '" + j.name + "'"};
    }
    m.set_skeleton(skel);  // the frames below are indexed by its joints

    const int joint_count = skel.joint_count();
    m.frame_time_s = frame_time_s;
    m.frame_count = static_cast<int>(sample_times.size());
    m.rotations.resize(static_cast<size_t>(m.frame_count) * joint_count);
    m.translations.resize(static_cast<size_t>(m.frame_count) * joint_count);
    std::vector<char> moves(joint_count, 0);
    std::vector<Matrix4> g;
    std::vector<Eigen::Quaterniond> world(joints.size());
    for (int f = 0; f < m.frame_count; ++f) {
      globals_at(sample_times[f], g);
      for (int j = 0; j < n; ++j) {
        if (is_end[j]) continue;
        world[j] = (rotation_of(g[j]) * rest_rot[j].conjugate()).normalized();
        const int k = index[j];
        const int p = joints[j].parent;
        const Eigen::Vector3d pos = g[j].topRightCorner<3, 1>();
        if (p < 0) {
          m.rotation(f, k) = world[j];
          m.translation(f, k) = pos;
        } else {
          m.rotation(f, k) = (world[p].conjugate() * world[j]).normalized();
          m.translation(f, k) = world[p].conjugate() * (pos - g[p].topRightCorner<3, 1>());
        }
        const Eigen::Vector3d& o = skel.joints[k].offset;
        // Above float noise of FBX/glTF/Collada files (about 1e-5 relative), far below any real
        // bone translation: a joint whose position never leaves its OFFSET gets no position
        // channels.
        if ((m.translation(f, k) - o).norm() > 1e-4 * std::max(1.0, o.norm())) moves[k] = 1;
      }
    }
    for (int k = 0; k < joint_count; ++k) {
      Joint& joint = skel.joints[k];
      if (joint.parent < 0 || moves[k])
        joint.channels = {Channel::Xposition, Channel::Yposition, Channel::Zposition,
                          Channel::Zrotation, Channel::Xrotation, Channel::Yrotation};
      else
        joint.channels = {Channel::Zrotation, Channel::Xrotation, Channel::Yrotation};
      if (!moves[k] && joint.parent >= 0)
        for (int f = 0; f < m.frame_count; ++f) m.translation(f, k) = joint.offset;
    }
    m.set_skeleton(std::move(skel));  // with the channels found above
    for (const Eigen::Quaterniond& q : m.rotations)
      if (!q.coeffs().allFinite()) return Error{path + ": the animation has non-finite rotations"};
    for (const Eigen::Vector3d& t : m.translations)
      if (!t.allFinite()) return Error{path + ": the animation has non-finite positions"};
    return out;
  } catch (const std::exception& e) {
    return Error{path + ": cannot read: " + e.what()};
  }
}

}  // namespace manimo
