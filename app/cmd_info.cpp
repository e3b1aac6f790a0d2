// `manimo info FILE...`: one JSON line per BVH file, one JSON object per space file.
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "app/cli_support.h"
#include "app/commands.h"
#include "app/json_numbers.h"
#include "core/bvh/bvh.h"
#include "core/bvh/clip_inputs.h"
#include "core/space/space_file.h"

namespace manimo::app {
namespace {

using nlohmann::json;

int print_space_info(const std::string& path) {
  auto space = load_space(path);
  if (!space) return fail(space.error());
  const Space& s = *space;
  const SpaceParameters& p = s.parameters;
  json clips = json::array();
  for (int i = 0; i < s.clip_count(); ++i)
    clips.push_back({{"name", s.clips[i].name},
                     {"file", s.clips[i].file},
                     {"label", s.clips[i].label},
                     {"coordinates", coords_json(s.coords, i)}});
  json out = {{"space", path},
              {"version", kSpaceFileVersion},
              {"clip_count", s.clip_count()},
              {"sample_count", s.sample_count()},
              {"dense_sample_count", static_cast<int>(s.recipes.size())},
              {"dims", s.dims()},
              {"frames", s.frames},
              {"fps", display_fps(s.frame_time_s)},
              {"skeleton_joints", s.skeleton.joint_count()},
              {"body_root", s.skeleton.joints[s.body_root].name},
              {"reference", s.clips[s.reference].name},
              {"cyclic", s.cyclic},
              {"neighbors_used", s.neighbors_used},
              {"parameters",
               {{"dims", p.dims},
                {"neighbors", p.neighbors},
                {"epsilon", p.epsilon},
                {"samples", p.samples},
                {"lambda", p.lambda},
                {"time_limit_s", p.time_limit_s},
                {"frames", p.frames},
                {"cycle", p.cycle == CycleMode::Auto ? "auto" : "none"},
                {"seed", p.seed},
                {"passes", p.passes}}},
              {"residual_variance", s.residual_variance},
              {"clip_residual_variance", s.clip_residual_variance},
              {"notes", s.notes},
              {"clips", clips}};
  std::printf("%s\n", out.dump().c_str());
  return 0;
}

void print_warnings(const BvhReadResult& r) {
  for (const std::string& w : r.warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
}

// One JSON object on one line, keys in the documented order. fps is rounded to 0.001 because files
// store the frame time with few digits (1 / 0.0333333 = 30.00003 is meant as 30).
int print_bvh_info(const std::string& path) {
  const Result<BvhReadResult> r = read_bvh(path);
  if (!r) {
    std::fprintf(stderr, "%s\n", r.error().c_str());
    return 1;
  }
  print_warnings(*r);
  const Motion& m = r->motion;
  const nlohmann::ordered_json info = {{"file", path},
                                       {"joints", m.joint_count()},
                                       {"frames", m.frame_count},
                                       {"fps", display_fps(m.frame_time_s)},
                                       {"duration_s", round_decimals(m.duration_s(), 6)},
                                       {"channels", m.skeleton.channel_count()}};
  std::printf("%s\n",
              info.dump(-1, ' ', false, nlohmann::ordered_json::error_handler_t::replace).c_str());
  std::fflush(stdout);
  return 0;
}

int run_info(const std::vector<std::string>& files) {
  int exit_code = 0;
  for (const std::string& f : files) {
    const int rc = has_bvh_extension(f) ? print_bvh_info(f) : print_space_info(f);
    if (rc != 0) exit_code = 1;
  }
  return exit_code;
}

}  // namespace

void add_info_command(CLI::App& cli, Action& action) {
  auto files = std::make_shared<std::vector<std::string>>();
  CLI::App* info = cli.add_subcommand(
      "info", "Print one JSON line per file: {file, joints, frames, fps, duration_s, channels}");
  info->add_option("files", *files, "BVH files (or space files)")->required();
  info->callback([&action, files] { action = [files] { return run_info(*files); }; });
}

}  // namespace manimo::app
