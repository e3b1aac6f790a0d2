#include "ui/actions/demo_library.h"

#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "core/demo/demo_spaces.h"
#include "ui/actions/editor_actions.h"
#include "ui/actions/space_cache.h"
#include "ui/engine/engine_core.h"

namespace manimo::ui {

namespace {
BuildRequest request_for(const std::string& demo_dir, const DemoSpaceSpec& spec) {
  BuildRequest r;
  r.name = spec.name;
  r.params = spec.parameters;
  for (const std::string& f : spec.files)
    r.files.push_back((std::filesystem::path(demo_dir) / f).string());
  return r;
}
}  // namespace

SpaceParameters demo_build_params(const std::string& group_type) {
  return demo_space_parameters(group_type);
}

Result<std::vector<BuildRequest>> demo_build_requests(const std::string& demo_dir) {
  Result<std::vector<DemoSpaceSpec>> specs = read_demo_space_specs(demo_dir);
  if (!specs) return Error{specs.error()};
  std::vector<BuildRequest> out;
  for (const DemoSpaceSpec& s : *specs) out.push_back(request_for(demo_dir, s));
  return out;
}

std::string demo_cache_path(const std::string& space_name, const std::string& key) {
  const std::string dir = manimo_cache_dir();
  if (dir.empty()) return "";
  return dir + "/demo-" + file_stem_for(space_name) + "-" + key + ".space";
}

void editor_open_demo(EditorState& state, const Engine& engine, const std::string& demo_dir) {
  Result<std::vector<DemoSpaceSpec>> specs = read_demo_space_specs(demo_dir);
  if (!specs) {
    editor_error(state, specs.error());
    return;
  }
  log_open(state.log, demo_dir);
  BuildPanelState& b = state.build;
  b.demo_started = std::chrono::steady_clock::now();
  b.demo_waiting = static_cast<int>(specs->size());
  b.demo_ready = 0;
  for (const DemoSpaceSpec& spec : *specs) {
    BuildRequest r = request_for(demo_dir, spec);
    r.demo = true;
    // An unreadable clip gives no key: build (and report the clip) instead of caching.
    if (Result<std::string> key = demo_space_key(demo_dir, spec)) {
      r.cache_path = demo_cache_path(spec.name, *key);
      std::error_code ec;
      const std::string shipped = demo_prebuilt_space_path(demo_dir, spec);
      if (demo_prebuilt_key(demo_dir, spec) == *key && std::filesystem::exists(shipped, ec))
        r.open_path = shipped;
      else if (!r.cache_path.empty() && std::filesystem::exists(r.cache_path, ec))
        r.open_path = r.cache_path;
    }
    r.activate = false;  // the first to finish becomes active; the rest wait in the switcher
    editor_queue_build(state, std::move(r));
  }
  editor_poll_build(state, engine);  // starts the first
}

}  // namespace manimo::ui
