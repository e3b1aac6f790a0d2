// Reading and writing a clip in any format Manimo knows, in one place, so every command
// and the editor take the same files: BVH (.bvh), FBX (.fbx), glTF 2.0 (.gltf, .glb) and
// Collada (.dae) in; BVH and glTF out.
// Clips are brought to the internal convention (Y-up, centimetres, clip_convention.h)
// after reading; writers take the internal convention and write the one asked for.
#pragma once
#include <string>
#include <vector>

#include "core/base/result.h"
#include "core/motion/clip_convention.h"
#include "core/motion/motion.h"

namespace manimo {

// Extensions read_clip_file accepts (any case).
bool has_clip_extension(const std::string& path);
const char* clip_format_name(const std::string& path);  // "BVH", "FBX", "glTF", "Collada", ""

struct ClipFile {
  Motion motion;                      // internal convention (Y-up, cm)
  ClipConvention source;              // the file's convention, detected or as chosen
  ConventionGuess guess;              // what detection measured (also when overridden)
  std::vector<std::string> warnings;  // the reader's "FILE:LINE: ..." warnings
  // What was decided: "FILE: Z-up, m (detected: body 1.71 m tall); converted to Y-up, cm",
  // "FILE: 2 hierarchies; using 'Hips' (the animated one), ignoring 'Prop'".
  std::vector<std::string> notes;
  int hierarchies = 1;  // hierarchies in the file (all kept unless one was asked for)
};

// Reads any clip format. `one_hierarchy`: keep only the most animated hierarchy (what a
// space needs) and note the others. Errors name the file (and line for BVH).
Result<ClipFile> read_clip_file(const std::string& path, const ConventionChoice& choice = {},
                                bool one_hierarchy = false);

// Writes an internal-convention motion: ".bvh" in `target`'s convention, ".glb"/".gltf" as
// glTF (which is always Y-up, metres). Atomic; errors name the path.
Status write_clip_file(const std::string& path, const Motion& motion,
                       const ClipConvention& target = {});

}  // namespace manimo
