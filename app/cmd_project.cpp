// `manimo project SPACE CLIP...`: one JSON line per clip (file, coordinates, nearest, distance).
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "app/cli_support.h"
#include "app/commands.h"
#include "app/json_numbers.h"
#include "app/json_output.h"
#include "core/space/sample_replay.h"
#include "core/space/space_file.h"
#include "core/space/space_projection.h"

namespace manimo::app {
namespace {

using nlohmann::json;

struct ProjectArgs {
  std::string space;
  std::vector<std::string> clips;
  ConventionArgs convention;
};

int run_project(const ProjectArgs& a) {
  // Dense samples are replayed as projection needs them (the nearest samples' features).
  auto space = load_space(a.space, DenseSamples::OnDemand);
  if (!space) return fail(space.error());
  auto clips = read_clips(a.clips, a.convention, "project");
  if (!clips) return fail(clips.error());
  if (!space->projection.stored() && space->embedded_count() <= kMaxRebuiltProjectionSamples)
    replay_all_samples(*space);  // an older file: its ISOMAP is re-run over every sample
  auto projector = make_space_projector(*space);
  if (!projector) return fail(a.space + ": " + projector.error());
  for (const SourceClip& c : *clips) {
    auto p = project_clip(*space, *projector, c);
    if (!p) return fail(p.error());
    std::vector<double> coords(p->coordinates.data(),
                               p->coordinates.data() + p->coordinates.size());
    json line = {{"file", c.file},
                 {"coordinates", coords},
                 {"nearest", space->clips[p->nearest_clip].name},
                 {"distance", p->nearest_distance}};
    print_json_line(line, "project");
  }
  return 0;
}

}  // namespace

void add_project_command(CLI::App& cli, Action& action) {
  auto args = std::make_shared<ProjectArgs>();
  CLI::App* c = cli.add_subcommand("project",
                                   "Place clips in an existing space; one JSON line per clip: "
                                   "file, coordinates, nearest source "
                                   "clip and its feature distance");
  c->add_option("SPACE", args->space, "The space file")->required();
  c->add_option("CLIP", args->clips, "Clips (BVH, FBX, glTF, Collada) of the space's motion type")
      ->required();
  add_convention_options(c, args->convention);
  c->callback([args, &action] { action = [args] { return run_project(*args); }; });
}

}  // namespace manimo::app
