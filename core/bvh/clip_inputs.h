// Turning what a user names on the command line (BVH files and folders of them) into the
// clips a space is built from. One place, so every command reports the same errors.
#pragma once
#include <string>
#include <vector>

#include "core/base/result.h"
#include "core/motion/clip_convention.h"
#include "core/motion/source_clip.h"

namespace manimo {

bool has_bvh_extension(const std::string& path);  // ".bvh", any case

// Files as given; folders become their clip files (.bvh, .fbx, .gltf, .glb, .dae; see
// clip_file.h) in sorted order (not recursive).
// Errors: "PATH: no such file or folder", "DIR: no clip files (.bvh, .fbx, .gltf, .glb, .dae)
// in this folder".
Result<std::vector<std::string>> expand_bvh_inputs(const std::vector<std::string>& inputs);

// Reads each file (any clip format) as a SourceClip named by its file stem, in the internal
// convention (Y-up, cm; SourceClip::convention says what the file used) and with one
// hierarchy (the animated one). Reader warnings are appended to `warnings`, decisions
// (conversions, hierarchies left out) to `notes`; every file is read: one
// unreadable file is its one-line error; several are one line each, then "K of N input files
// cannot be read (listed above)".
Result<std::vector<SourceClip>> read_source_clips(const std::vector<std::string>& files,
                                                  std::vector<std::string>& warnings,
                                                  std::vector<std::string>& notes,
                                                  const ConventionChoice& choice = {});
// As above, with the notes appended to `warnings`.
Result<std::vector<SourceClip>> read_source_clips(const std::vector<std::string>& files,
                                                  std::vector<std::string>& warnings);

}  // namespace manimo
