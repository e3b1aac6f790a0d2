// Turning what a user names on the command line (BVH files and folders of them) into the
// clips a space is built from. One place, so every command reports the same errors.
#pragma once
#include <string>
#include <vector>

#include "core/base/result.h"
#include "core/motion/source_clip.h"

namespace manimo {

bool has_bvh_extension(const std::string& path);  // ".bvh", any case

// Files as given; folders become their .bvh files in sorted order (not recursive).
// Errors: "PATH: no such file or folder", "DIR: no .bvh files in this folder".
Result<std::vector<std::string>> expand_bvh_inputs(const std::vector<std::string>& inputs);

// Reads each file as a SourceClip named by its file stem. Reader warnings are appended to
// `warnings`; the first unreadable file is the error.
Result<std::vector<SourceClip>> read_source_clips(const std::vector<std::string>& files,
                                                  std::vector<std::string>& warnings);

}  // namespace manimo
