// FBX, glTF 2.0 (.gltf/.glb) and Collada skeletal animation, read through assimp.
//
// The skeleton is every node an animation channel or a mesh bone names, with their common
// ancestor as the root (or, when that ancestor is not itself a joint, each of its children
// that holds joints: several hierarchies). Nodes above the root (an armature object, a unit
// scale, an axis fix) are baked into the root's motion and the offsets.
// Joints come out the BVH way: rest rotations are identity in world axes and OFFSETs are
// the rest positions' differences, so the local rotations equal those of the BVH the file
// was made from (whatever bone rolls the tool chose). The rest is the bind pose where a mesh
// is skinned to the joint, otherwise the node's transform; an FBX without a skinned mesh
// gets a warning (Blender writes its bone nodes at the current frame, not the rest).
// Leaf nodes named "..._end" without animation become their parent's End Site. Roots get 6
// channels; other joints get 3 rotation channels, or 6 when their translation moves. Frames: the
// first animation's keys when they are evenly spaced, otherwise that animation resampled (linear
// positions, slerped rotations) at the median key spacing; a warning says so. A file without
// animation gives a skeleton with no frames.
#pragma once
#include <string>

#include "core/base/result.h"
#include "core/bvh/bvh.h"

namespace manimo {

// ".fbx", ".gltf", ".glb", ".dae" in any case.
bool has_scene_extension(const std::string& path);

// Errors: "FILE: cannot read: <assimp's reason>", "FILE: no skeleton ...".
Result<BvhReadResult> read_scene_clip(const std::string& path);

}  // namespace manimo
