// The demo library's three spaces (grabs, walks, step-overs) as the editor opens them, and
// their prebuilt copies that `manimo generate-demo DIR` ships in DIR/spaces/:
//   DIR/spaces/GROUP.space   the space built from DIR/GROUP/*.bvh with demo_space_parameters
//   DIR/spaces/GROUP.json    {"key": ...}: the demo_space_key it was built for
// The key covers the parameters and the clips' names (relative to DIR) and bytes, never
// absolute paths, so a key computed in any clone matches; the spaces record clip files
// relative to DIR for the same reason. The editor opens a prebuilt space only when its key
// matches the current clips and parameters, so an edited clip or new parameters rebuild.
// The build parameters live here, once, for the generator and the editor.
#pragma once
#include <string>
#include <vector>

#include "core/base/result.h"
#include "core/space/space.h"

namespace manimo {

// One group of DIR/library.json as a space to build.
struct DemoSpaceSpec {
  std::string name;                // shown in the editor's space switcher ("grabs")
  std::string type;                // "grab", "walk" or "step-over"
  std::string directory;           // the group's directory, also the prebuilt file's stem
  std::vector<std::string> files;  // clip files relative to DIR, as library.json lists them
  SpaceParameters parameters;
};

// The demo's build parameters: few clips, so a modest N keeps a build fast. Walks loop
// (cycle auto); grabs and step-overs are one-shot.
SpaceParameters demo_space_parameters(const std::string& group_type);

// The groups of DIR/library.json, grabs first (as the paper's Fig. 4), then the file's
// order. Errors: a missing or malformed library.json, a group without clips.
Result<std::vector<DemoSpaceSpec>> read_demo_space_specs(const std::string& demo_dir);

// 16 hex digits: FNV-1a 64 over the parameters and each clip's relative name and bytes.
// Errors: an unreadable clip file.
Result<std::string> demo_space_key(const std::string& demo_dir, const DemoSpaceSpec& spec);

std::string demo_prebuilt_space_path(const std::string& demo_dir, const DemoSpaceSpec& spec);
std::string demo_prebuilt_key_path(const std::string& demo_dir, const DemoSpaceSpec& spec);
// The key recorded beside the prebuilt space, "" when there is none or it is unreadable.
std::string demo_prebuilt_key(const std::string& demo_dir, const DemoSpaceSpec& spec);

// Builds every group of DIR/library.json and writes DIR/spaces/GROUP.space and .json
// (atomically). Deterministic: the same clips give the same bytes. Errors: reading the
// library, a build failure, or a build that stopped at its time limit (its file would then
// depend on the machine's speed).
struct DemoSpacesReport {
  int space_count = 0;
  int file_count = 0;
  size_t byte_count = 0;
};
Result<DemoSpacesReport> write_demo_spaces(const std::string& demo_dir);

}  // namespace manimo
