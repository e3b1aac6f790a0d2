// `manimo info FILE... [--up auto|y|z] [--unit auto|cm|m|in]`: one JSON line per clip file (any
// format), one JSON object per space file.
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "app/cli_support.h"
#include "app/commands.h"
#include "app/json_numbers.h"
#include "app/json_output.h"
#include "core/bvh/bvh.h"
#include "core/bvh/clip_file.h"
#include "core/bvh/clip_inputs.h"
#include "core/space/space_file.h"

namespace manimo::app {
namespace {

using nlohmann::json;

int print_space_info(const std::string& path) {
  auto space = load_space(path, DenseSamples::OnDemand);  // no motion is shown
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
              {"version", s.file_version},  // the file's, not this build's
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
                {"passes", p.passes},
                {"keep_effector", p.keep_effector}}},
              {"residual_variance", s.residual_variance},
              {"clip_residual_variance", s.clip_residual_variance},
              {"notes", s.notes},
              {"clips", clips}};
  print_json_line(out, "info");
  return 0;
}

const char* up_option(UpAxis up) { return up == UpAxis::Z ? "z" : "y"; }

// One JSON object on one line, keys in the documented order. fps is rounded to 0.001 because files
// store the frame time with few digits (1 / 0.0333333 = 30.00003 is meant as 30). up and unit
// are the file's convention (detected, or as given) in --up/--unit words.
int print_clip_info(const std::string& path, const ConventionChoice& choice) {
  const Result<ClipFile> r = read_clip_file(path, choice);
  if (!r) {
    std::fprintf(stderr, "%s\n", r.error().c_str());
    return 1;
  }
  for (const std::string& w : r->warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
  for (const std::string& n : r->notes) std::fprintf(stderr, "note: %s\n", n.c_str());
  const Motion& m = r->motion;
  const nlohmann::ordered_json info = {{"file", path},
                                       {"joints", m.joint_count()},
                                       {"frames", m.frame_count},
                                       {"fps", display_fps(m.frame_time_s)},
                                       {"duration_s", round_decimals(m.duration_s(), 6)},
                                       {"channels", m.skeleton().channel_count()},
                                       {"format", clip_format_name(path)},
                                       {"up", up_option(r->source.up)},
                                       {"unit", unit_name(r->source.unit)},
                                       {"hierarchies", r->hierarchies}};
  print_json_line(info, "info");
  std::fflush(stdout);
  return 0;
}

int run_info(const std::vector<std::string>& files, const ConventionArgs& convention) {
  auto choice = parse_convention_choice(convention.up, convention.unit);
  if (!choice) return fail(choice.error());
  int exit_code = 0;
  for (const std::string& f : files) {
    const int rc = has_clip_extension(f) ? print_clip_info(f, *choice) : print_space_info(f);
    if (rc != 0) exit_code = 1;
  }
  return exit_code;
}

}  // namespace

void add_info_command(CLI::App& cli, Action& action) {
  auto files = std::make_shared<std::vector<std::string>>();
  auto convention = std::make_shared<ConventionArgs>();
  CLI::App* info = cli.add_subcommand(
      "info",
      "Print one JSON line per clip: {file, joints, frames, fps, duration_s, channels, format, up, "
      "unit, hierarchies}");
  info->add_option("files", *files, "Clips (BVH, FBX, glTF, Collada) or space files")->required();
  add_convention_options(info, *convention);
  info->callback([&action, files, convention] {
    action = [files, convention] { return run_info(*files, *convention); };
  });
}

}  // namespace manimo::app
