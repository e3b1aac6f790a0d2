// The demo library (assets/demo, made by `manimo generate-demo`) as the editor opens it:
// three spaces the user switches between, grabs first (as in the paper's Fig. 4), then
// walks and step-overs. Each group of library.json becomes one build request; its
// parameters come from core/demo/demo_spaces.h (shared with the generator).
#pragma once
#include <string>
#include <vector>

#include "core/base/result.h"
#include "ui/actions/editor_state.h"
#include "ui/model/engine.h"

namespace manimo::ui {

// Build parameters for the demo (core's demo_space_parameters in the editor's form).
SpaceParameters demo_build_params(const std::string& group_type);

// One request per group in DIR/library.json, in the order the editor shows them (grabs
// first), with absolute clip files. Errors: a missing or malformed library.json, a group
// without clips.
Result<std::vector<BuildRequest>> demo_build_requests(const std::string& demo_dir);

// Where a built demo space is cached: $XDG_CACHE_HOME/manimo (or ~/.cache/manimo)
// /demo-NAME-KEY.space, KEY being core's demo_space_key (parameters, clip names relative to
// the demo dir and bytes), so an edited library or new parameters never reuse a stale space.
// "" when no cache directory exists.
std::string demo_cache_path(const std::string& space_name, const std::string& key);

// Opens each demo space from the first of these that fits: the prebuilt DIR/spaces/GROUP.space
// when its recorded key matches the current clips and parameters, the user's cache, or a
// build queued on the worker (the first to finish becomes the active space; the UI stays
// live meanwhile). A damaged file falls back to the next. Errors become messages. When all
// are there, the log says `ready spaces=N seconds=S` (S since this call).
void editor_open_demo(EditorState& state, const Engine& engine, const std::string& demo_dir);

}  // namespace manimo::ui
