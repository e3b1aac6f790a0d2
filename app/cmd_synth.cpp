// `manimo synth SPACE --at X,Y[,...] -o OUT.bvh|OUT.glb|OUT.gltf [--neighbors K]
// [--clip-blend M]`: one JSON
// line on stdout.
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "app/cli_support.h"
#include "app/commands.h"
#include "app/json_numbers.h"
#include "app/json_output.h"
#include "core/base/output_path.h"
#include "core/bvh/bvh.h"
#include "core/bvh/clip_file.h"
#include "core/space/sample_replay.h"
#include "core/space/space_file.h"
#include "core/space/synthesis.h"

namespace manimo::app {
namespace {

using nlohmann::json;

struct SynthArgs {
  std::string space, at, output;
  int neighbors = 4;
  int clip_blend = 0;
};

int run_synth(const SynthArgs& a) {
  auto point = parse_point(a.at);
  if (!point) return fail(point.error());
  if (auto w = check_writable_target(a.output); !w) return fail(w.error());
  // Only the samples the point blends are replayed (sample_replay.h).
  auto space = load_space(a.space, DenseSamples::OnDemand);
  if (!space) return fail(space.error());
  if (point->size() != space->dims())
    return fail("--at: the space has " + std::to_string(space->dims()) + " dimensions, got " +
                std::to_string(point->size()) + " coordinates");
  if (a.neighbors < 1)
    return fail("--neighbors must be at least 1 (got " + std::to_string(a.neighbors) + ")");
  if (a.clip_blend < 0)
    return fail("--clip-blend must be at least 0 (got " + std::to_string(a.clip_blend) + ")");
  SynthesisOptions o;
  o.neighbors = a.neighbors;
  o.clip_blend = a.clip_blend;
  auto r = synthesize_replaying(*space, *point, o);
  if (!r) return fail(r.error());
  if (auto w = write_clip_file(a.output, r->motion, space->source_convention); !w)
    return fail(w.error());
  json neighbors = json::array();
  for (size_t i = 0; i < r->neighbors.size(); ++i)
    neighbors.push_back({{"index", r->neighbors[i]},
                         {"name", sample_name(*space, r->neighbors[i])},
                         {"weight", r->weights[i]}});
  std::vector<double> at(point->data(), point->data() + point->size());
  json clips = json::array();
  for (const ClipWeight& c : r->clips)
    clips.push_back(
        {{"index", c.clip}, {"name", sample_name(*space, c.clip)}, {"weight", c.weight}});
  json out = {{"file", a.output},
              {"coordinates", at},
              {"frames", r->motion.frame_count},
              {"neighbors", neighbors},
              {"nearest_distance", r->nearest_distance},
              {"outside", r->outside_data}};
  if (!r->clips.empty()) out["clips"] = clips;
  if (r->outside_data)
    std::fprintf(stderr,
                 "synth: note: the point is outside the data (%.4g from the nearest sample)\n",
                 r->nearest_distance);
  print_json_line(out, "synth");
  return 0;
}

}  // namespace

void add_synth_command(CLI::App& cli, Action& action) {
  auto args = std::make_shared<SynthArgs>();
  CLI::App* c = cli.add_subcommand(
      "synth", "Synthesise the motion at a point of a space and write it as BVH");
  c->add_option("SPACE", args->space, "The space file")->required();
  c->add_option("--at", args->at, "The point: X,Y[,...] (one number per dimension)")->required();
  c->add_option("-o,--output", args->output,
                "The file to write: .bvh (the sources' axes and unit), .glb or .gltf")
      ->required();
  c->add_option("--neighbors", args->neighbors, "k nearest samples to blend")
      ->capture_default_str();
  c->add_option("--clip-blend", args->clip_blend,
                "Blend the M clips with the largest expanded weights instead of the samples "
                "(0: the samples, as the paper)")
      ->capture_default_str();
  c->callback([args, &action] { action = [args] { return run_synth(*args); }; });
}

}  // namespace manimo::app
