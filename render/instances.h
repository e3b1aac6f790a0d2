// Turning posed skeletons into the per-instance records the instanced meshes
// draw. CPU-only, so the geometry rules are tested without a GL context.
#pragma once
#include <vector>

#include "render/scene/scene.h"

namespace manimo::render {

// One instanced sphere or tapered cylinder, in the layout the mesh shader reads.
// Sphere: p0 = centre xyz + radius. Cylinder: p0 = start xyz + start radius,
// p1 = end xyz + end radius.
struct MeshInstance {
  float p0[4];
  float p1[4];
  float color[4];
};

// A soft round shadow on the ground: centre (x, z), radius and darkness in [0, 1].
struct BlobInstance {
  float x, z, radius, strength;
};

// About the character's standing height, from its bone lengths only, so it does not change
// with the pose (bone thickness, grid spacing and shadow size scale with it). >= 1.
float character_scale(const SkeletonPose& pose);

// Appends one tapered cylinder per bone and one sphere per joint a bone meets.
void append_skeleton_instances(const SkeletonPose& pose, float scale,
                               std::vector<MeshInstance>& bones, std::vector<MeshInstance>& joints);

// Appends shadow blobs under the joints and along the bones: darker and tighter near the
// ground (contact marks), wider and fainter higher up.
void append_shadow_blobs(const SkeletonPose& pose, float scale, float ground_y,
                         std::vector<BlobInstance>& blobs);

}  // namespace manimo::render
