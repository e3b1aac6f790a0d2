#include "render/instances.h"

#include <algorithm>
#include <cmath>

namespace manimo::render {

namespace {
// A bone from `from` to `to` with radii scaled from the character height.
struct Bone {
  Eigen::Vector3d from, to;
  int from_joint, to_joint;  // to_joint = -1 for an End Site
};

// Calls f(Bone) for each drawable bone of the pose.
template <class F>
void for_each_bone(const SkeletonPose& pose, F&& f) {
  const int n = static_cast<int>(std::min(pose.joint_positions.size(), pose.parents.size()));
  const bool has_end_sites = pose.end_sites.size() == pose.joint_positions.size();
  for (int j = 0; j < n; ++j) {
    const int p = pose.parents[j];
    if (p >= 0 && p < j && (pose.joint_positions[j] - pose.joint_positions[p]).norm() > 1e-6)
      f(Bone{pose.joint_positions[p], pose.joint_positions[j], p, j});
    if (has_end_sites && (pose.end_sites[j] - pose.joint_positions[j]).norm() > 1e-6)
      f(Bone{pose.joint_positions[j], pose.end_sites[j], j, -1});
  }
}

void set3(float* dst, const Eigen::Vector3d& p, float w) {
  dst[0] = static_cast<float>(p.x());
  dst[1] = static_cast<float>(p.y());
  dst[2] = static_cast<float>(p.z());
  dst[3] = w;
}

void set_color(float* dst, const Rgba& c, float lighten) {
  dst[0] = c.r + (1 - c.r) * lighten;
  dst[1] = c.g + (1 - c.g) * lighten;
  dst[2] = c.b + (1 - c.b) * lighten;
  dst[3] = c.a;
}
}  // namespace

float character_scale(const SkeletonPose& pose) {
  double total = 0;
  for_each_bone(pose, [&](const Bone& b) { total += (b.to - b.from).norm(); });
  // A human's bones sum to a bit over twice its height (two legs, two arms, the spine).
  return std::max(1.0f, static_cast<float>(total / 2.3));
}

// Bone thickness by limb, not by bone: a limb is a chain of bones from the root or a joint
// where the body branches to where it ends. Limbs that end free (arms, legs, the neck) all
// get one radius, tapering evenly along each, so a thigh and a shin meet at the knee with
// the same width and a short first bone (a clavicle, a hip offset) is no thinner than the
// rest of its arm or leg; chains between two branch points (the spine) are the torso.
namespace {
struct LimbRadii {
  std::vector<float> from, to;  // per bone, at its two ends
};

template <class BoneList>
LimbRadii limb_radii(const BoneList& list, int joints, float scale) {
  const int n = static_cast<int>(list.size());
  std::vector<int> out_count(joints, 0), in_bone(joints, -1), out_bone(joints, -1);
  for (int i = 0; i < n; ++i) {
    ++out_count[list[i].from_joint];
    out_bone[list[i].from_joint] = i;
    if (list[i].to_joint >= 0) in_bone[list[i].to_joint] = i;
  }
  auto length = [&](int i) { return (list[i].to - list[i].from).norm(); };
  const float limb = 0.018f * scale, torso = 0.026f * scale, tip = 0.65f;
  LimbRadii r;
  r.from.resize(n), r.to.resize(n);
  for (int i = 0; i < n; ++i) {
    // Up to where its chain starts (the root or a branch), down to where it ends.
    double before = 0, after = 0;
    for (int j = list[i].from_joint; out_count[j] == 1 && in_bone[j] >= 0;
         j = list[in_bone[j]].from_joint)
      before += length(in_bone[j]);
    int last = i;
    while (list[last].to_joint >= 0 && out_count[list[last].to_joint] == 1) {
      last = out_bone[list[last].to_joint];
      after += length(last);
    }
    const bool free_end = list[last].to_joint < 0 || out_count[list[last].to_joint] == 0;
    const double total = before + length(i) + after;
    if (!free_end || total <= 0) {
      r.from[i] = r.to[i] = torso;
      continue;
    }
    // A short limb (a toe, a finger) is not drawn thicker than a fifth of its length.
    const float base = std::min(limb, std::max(0.004f * scale, 0.2f * static_cast<float>(total)));
    r.from[i] = base * (1 - (1 - tip) * static_cast<float>(before / total));
    r.to[i] = base * (1 - (1 - tip) * static_cast<float>((before + length(i)) / total));
  }
  return r;
}
}  // namespace

void append_skeleton_instances(const SkeletonPose& pose, float scale,
                               std::vector<MeshInstance>& bones,
                               std::vector<MeshInstance>& joints) {
  const size_t n = pose.joint_positions.size();
  thread_local std::vector<Bone> list;
  list.clear();
  for_each_bone(pose, [&](const Bone& b) { list.push_back(b); });
  const LimbRadii radii = limb_radii(list, static_cast<int>(n), scale);
  // Each joint's sphere must cover the widest bone end meeting it; 0 means no bone.
  thread_local std::vector<float> joint_radius;
  joint_radius.assign(n, 0.0f);
  for (size_t i = 0; i < list.size(); ++i) {
    const Bone& b = list[i];
    const float r_from = radii.from[i], r_to = radii.to[i];
    MeshInstance inst{};
    set3(inst.p0, b.from, r_from);
    set3(inst.p1, b.to, r_to);
    set_color(inst.color, pose.color, 0.0f);
    bones.push_back(inst);
    joint_radius[b.from_joint] = std::max(joint_radius[b.from_joint], r_from * 1.08f);
    if (b.to_joint >= 0) {
      joint_radius[b.to_joint] = std::max(joint_radius[b.to_joint], r_to * 1.08f);
    } else {  // the End Site gets a sphere of its own, capping the bone's thin end
      MeshInstance cap{};
      set3(cap.p0, b.to, r_to);
      set_color(cap.color, pose.color, 0.25f);
      joints.push_back(cap);
    }
  }
  for (int h : pose.heads) {
    if (h < 0 || h >= static_cast<int>(n) || h >= static_cast<int>(pose.parents.size())) continue;
    const int p = pose.parents[h];
    if (p < 0 || p >= static_cast<int>(n)) continue;
    const Eigen::Vector3d along = pose.joint_positions[h] - pose.joint_positions[p];
    if (along.norm() < 1e-6) continue;
    // About a head's size for the character's height, sitting on the neck's end.
    const float radius = 0.045f * scale;
    MeshInstance head{};
    set3(head.p0, pose.joint_positions[h] + along.normalized() * (0.8 * radius), radius);
    set_color(head.color, pose.color, 0.25f);
    joints.push_back(head);
  }
  for (size_t j = 0; j < n; ++j) {
    if (joint_radius[j] <= 0) continue;
    MeshInstance inst{};
    set3(inst.p0, pose.joint_positions[j], joint_radius[j]);
    set_color(inst.color, pose.color, 0.25f);
    joints.push_back(inst);
  }
}

void append_shadow_blobs(const SkeletonPose& pose, float scale, float ground_y,
                         std::vector<BlobInstance>& blobs) {
  // One blob per bone end and one mid-bone for long bones: few enough that a software
  // rasteriser does not pay for heavy overdraw, dense enough to read as one soft shadow.
  auto add = [&](const Eigen::Vector3d& p) {
    const float h = std::max(0.0f, static_cast<float>(p.y()) - ground_y);
    const float strength = 0.65f * std::exp(-h / (0.35f * scale));
    if (strength < 0.05f) return;
    blobs.push_back({static_cast<float>(p.x()), static_cast<float>(p.z()),
                     0.05f * scale + 0.15f * h, strength});
  };
  for_each_bone(pose, [&](const Bone& b) {
    add(b.to);
    if ((b.to - b.from).norm() > 0.15 * scale) add(0.5 * (b.from + b.to));
    if (pose.parents[b.from_joint] < 0) add(b.from);  // the body root: no bone ends there
  });
}

}  // namespace manimo::render
