// The built-in demo library: every generated clip (9 grabs, 12 walks, 9 step-overs) with
// its sidecar parameters, and writing it to a directory as
//   DIR/library.json                       index: the three groups and their files
//   DIR/README.md                          what the library holds
//   DIR/grab/NAME.bvh, DIR/grab/NAME.json  (likewise walk/ and step_over/)
//   DIR/spaces/GROUP.space, .json          the three spaces prebuilt (core/demo/demo_spaces.h)
// The sidecars hold the parameters each clip was generated from (target, style, clearance),
// the ground truth for later evaluation. Generation is deterministic: the same code writes
// the same bytes (a test compares against the committed assets/demo/).
#pragma once
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/base/result.h"
#include "core/motion/motion.h"

namespace manimo {

// One generated clip. Valid when motion uses demo_skeleton() and name is a file stem.
struct DemoClip {
  std::string group;  // "grab", "walk" or "step_over" (also the directory name)
  std::string name;   // file stem, e.g. "grab_high_right"
  Motion motion;
  nlohmann::json parameters;  // the sidecar's contents
};

// The groups in the order the editor lists them: {group directory, space name, type}.
struct DemoGroup {
  const char* directory;
  const char* space_name;
  const char* type;
};
const std::vector<DemoGroup>& demo_groups();

std::vector<DemoClip> make_demo_clips();
nlohmann::json demo_library_index(const std::vector<DemoClip>& clips);

// Text of a JSON file as the library writes it (2-space indent, final newline).
std::string format_demo_json(const nlohmann::json& j);
std::string format_demo_readme();

struct DemoLibraryReport {
  int clip_count = 0;
  int space_count = 0;
  int file_count = 0;  // .bvh + .json + README.md + library.json + spaces/*
  size_t byte_count = 0;
};

// Creates DIR and its group directories as needed; each file is written atomically.
Result<DemoLibraryReport> write_demo_library(const std::string& dir);

}  // namespace manimo
