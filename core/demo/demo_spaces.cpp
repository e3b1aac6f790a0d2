#include "core/demo/demo_spaces.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "core/base/atomic_file.h"
#include "core/base/fnv1a.h"
#include "core/bvh/bvh.h"
#include "core/space/space_builder.h"
#include "core/space/space_file.h"

namespace manimo {

namespace fs = std::filesystem;

SpaceParameters demo_space_parameters(const std::string& group_type) {
  SpaceParameters p;
  p.samples = 600;
  p.time_limit_s = 1.0;
  p.cycle = group_type == "walk" ? CycleMode::Auto : CycleMode::None;
  p.seed = 1;
  // Grabs are asked for by where the hand goes: blends keep the wrist between its sources'
  // (core/space/effector_blend.h), so the space reaches the sidecars' plane.
  if (group_type == "grab") p.keep_effector = "RightHand";
  return p;
}

Result<std::vector<DemoSpaceSpec>> read_demo_space_specs(const std::string& demo_dir) {
  const std::string path = (fs::path(demo_dir) / "library.json").string();
  Result<std::string> text = read_file(path);
  if (!text) return Error{text.error()};
  const nlohmann::json j = nlohmann::json::parse(*text, nullptr, false);
  if (j.is_discarded() || !j.is_object() || !j.contains("groups") || !j["groups"].is_array())
    return Error{path + ": not a demo library (expected an object with a \"groups\" array)"};
  std::vector<DemoSpaceSpec> out;
  for (const auto& g : j["groups"]) {
    if (!g.is_object() || !g.contains("clips") || !g["clips"].is_array())
      return Error{path + ": a group has no \"clips\" array"};
    DemoSpaceSpec s;
    s.name = g.value("name", std::string("space"));
    s.type = g.value("type", std::string());
    s.directory = g.value("directory", s.name);
    s.parameters = demo_space_parameters(s.type);
    for (const auto& c : g["clips"])
      if (c.is_object() && c.contains("bvh") && c["bvh"].is_string())
        s.files.push_back(c["bvh"].get<std::string>());
    if (s.files.empty()) return Error{path + ": group \"" + s.name + "\" has no clips"};
    out.push_back(std::move(s));
  }
  std::stable_partition(out.begin(), out.end(),
                        [](const DemoSpaceSpec& s) { return s.name.rfind("grab", 0) == 0; });
  return out;
}

Result<std::string> demo_space_key(const std::string& demo_dir, const DemoSpaceSpec& spec) {
  std::uint64_t h = kFnv1a64Offset;
  auto mix = [&h](std::string_view bytes) { h = fnv1a64(bytes, h); };
  const SpaceParameters& p = spec.parameters;
  char params[240];
  std::snprintf(params, sizeof params, "v3 b%d %d %d %.17g %d %.17g %.17g %d %d %llu %d\n",
                kSpaceBuilderRevision, p.dims, p.neighbors, p.epsilon, p.samples, p.lambda,
                p.time_limit_s, p.frames, p.cycle == CycleMode::Auto ? 1 : 0,
                static_cast<unsigned long long>(p.seed), p.passes);
  mix(params);
  mix(p.keep_effector + "\n");
  for (const std::string& f : spec.files) {
    Result<std::string> bytes = read_file((fs::path(demo_dir) / f).string());
    if (!bytes) return Error{bytes.error()};
    // The name as library.json spells it (relative, '/'), then the size: no two inputs mix alike.
    mix(fs::path(f).generic_string() + "\n" + std::to_string(bytes->size()) + "\n");
    mix(*bytes);
  }
  char hex[20];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
  return std::string(hex);
}

std::string demo_prebuilt_space_path(const std::string& demo_dir, const DemoSpaceSpec& spec) {
  return (fs::path(demo_dir) / "spaces" / (spec.directory + ".space")).string();
}

std::string demo_prebuilt_key_path(const std::string& demo_dir, const DemoSpaceSpec& spec) {
  return (fs::path(demo_dir) / "spaces" / (spec.directory + ".json")).string();
}

std::string demo_prebuilt_key(const std::string& demo_dir, const DemoSpaceSpec& spec) {
  Result<std::string> text = read_file(demo_prebuilt_key_path(demo_dir, spec));
  if (!text) return "";
  const nlohmann::json j = nlohmann::json::parse(*text, nullptr, false);
  if (!j.is_object() || !j.contains("key") || !j["key"].is_string()) return "";
  return j["key"].get<std::string>();
}

Result<DemoSpacesReport> write_demo_spaces(const std::string& demo_dir) {
  Result<std::vector<DemoSpaceSpec>> specs = read_demo_space_specs(demo_dir);
  if (!specs) return Error{specs.error()};
  const fs::path dir = fs::path(demo_dir) / "spaces";
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) return Error{dir.string() + ": cannot create directory: " + ec.message()};
  DemoSpacesReport report;
  for (const DemoSpaceSpec& spec : *specs) {
    Result<std::string> key = demo_space_key(demo_dir, spec);
    if (!key) return Error{key.error()};
    std::vector<SourceClip> clips;
    for (const std::string& f : spec.files) {
      Result<BvhReadResult> r = read_bvh((fs::path(demo_dir) / f).string());
      if (!r) return Error{r.error()};
      // The relative name: the file's bytes must not depend on where the library lives.
      clips.push_back({fs::path(f).stem().string(), f, std::move(r->motion)});
    }
    // A build that stops at its time limit depends on the machine's speed: a busy moment
    // gets a few more tries (a build that finishes is the same bytes whenever it runs).
    BuildStats stats;
    Result<Space> space = Error{""};
    for (int attempt = 0; attempt < 3; ++attempt) {
      stats = BuildStats{};
      space = build_space(clips, spec.parameters, {}, nullptr, &stats);
      if (!space || !stats.hit_time_limit) break;
    }
    if (!space) return Error{"demo space " + spec.name + ": " + space.error()};
    if (stats.hit_time_limit)
      return Error{"demo space " + spec.name + ": resampling stopped at its " +
                   std::to_string(spec.parameters.time_limit_s) +
                   " s time limit, so the file would depend on this machine's speed; retry on a "
                   "less loaded machine"};
    const std::string bytes = encode_space(*space);
    const std::string space_path = demo_prebuilt_space_path(demo_dir, spec);
    if (Status s = write_file_atomically(space_path, bytes); !s) return Error{s.error()};
    const nlohmann::json meta = {
        {"space", spec.name},
        {"type", spec.type},
        {"file", spec.directory + ".space"},
        {"key", *key},
        {"clips", spec.files.size()},
        {"samples", space->sample_count()},
        {"note",
         "key: FNV-1a 64 of the build parameters and the clips' names (relative to the demo "
         "directory) and bytes (core/demo/demo_spaces.h); the editor opens this space only when "
         "the "
         "key matches, otherwise it builds the space"}};
    const std::string text = meta.dump(2) + "\n";
    if (Status s = write_file_atomically(demo_prebuilt_key_path(demo_dir, spec), text); !s)
      return Error{s.error()};
    report.space_count += 1;
    report.file_count += 2;
    report.byte_count += bytes.size() + text.size();
  }
  return report;
}

}  // namespace manimo
