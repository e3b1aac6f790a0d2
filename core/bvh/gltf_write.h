// glTF 2.0 export of a motion (written with tinygltf): one node per joint (rest
// translation = OFFSET, identity rest rotation), one node per End Site ("<joint>_end"), a
// skin listing the joints (so Blender, three.js and engines make an armature), and one
// animation: per joint a rotation sampler (quaternions) and, for joints with position
// channels, a translation sampler, both LINEAR on the frame times.
// glTF is Y-up in metres: give the motion in the internal convention (Y-up, cm); lengths
// are divided by 100. Values are stored as 32-bit floats (1e-5 cm at 4 m from the origin).
#pragma once
#include <string>

#include "core/base/result.h"
#include "core/motion/motion.h"

namespace manimo {

// ".glb" writes binary glTF, ".gltf" JSON with the buffer embedded; atomic. Refuses what
// bvh_write_problem refuses (inconsistent sizes, non-finite values), naming the path.
Status write_gltf(const std::string& path, const Motion& motion);

bool has_gltf_extension(const std::string& path);  // ".glb" or ".gltf", any case

}  // namespace manimo
