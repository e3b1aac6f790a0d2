// `manimo project SPACE CLIP... [--no-refine]`: one JSON line per clip (file, coordinates,
// the ISOMAP point they were refined from, nearest clip, feature distances).
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "app/cli_support.h"
#include "app/commands.h"
#include "app/json_numbers.h"
#include "app/json_output.h"
#include "core/control/projection_refine.h"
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
  bool refine = true;
  int neighbors = 4;  // k of the syntheses the refinement compares, as `manimo synth` uses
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
    const auto list = [](const Eigen::VectorXd& v) {
      return std::vector<double>(v.data(), v.data() + v.size());
    };
    json line = {{"file", c.file},
                 {"coordinates", list(p->coordinates)},
                 {"nearest", space->clips[p->nearest_clip].name},
                 {"distance", p->nearest_distance}};
    if (a.refine) {
      SynthesisOptions so;
      so.neighbors = a.neighbors;
      auto r = refine_projected_point(*space, projector->basis, p->feature, p->coordinates, so);
      if (!r) return fail((c.file.empty() ? c.name : c.file) + ": " + r.error());
      line["coordinates"] = list(r->coordinates);
      line["isomap_coordinates"] = list(p->coordinates);
      line["synthesis_distance"] = {{"isomap", r->distance_before}, {"refined", r->distance_after}};
    }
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
  c->add_flag("!--no-refine", args->refine,
              "Report the ISOMAP out-of-sample point alone; by default it is refined to the "
              "nearby point where synthesis is nearest the clip (its feature distance before "
              "and after is printed)");
  c->add_option("--neighbors", args->neighbors,
                "k of the syntheses compared while refining (as manimo synth --neighbors)")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  c->callback([args, &action] { action = [args] { return run_project(*args); }; });
}

}  // namespace manimo::app
