// manimo quantities CLIP.bvh...        one JSON line per clip
// manimo quantities SPACE [--at X,Y]   the motion synthesised at the point (without --at:
//                                      one line per source clip of the space)
// Every line: {"motion": ..., "wrist_peak": [x, y, z], ..., "turn_rate": ...} in the body
// frame at the motion's start (core/control/quantities.h), the frame --target takes.
#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "app/cli_support.h"
#include "app/commands.h"
#include "app/json_output.h"
#include "app/quantity_json.h"
#include "core/bvh/bvh.h"
#include "core/bvh/clip_inputs.h"
#include "core/control/space_quantities.h"
#include "core/space/space_file.h"
#include "core/space/synthesis.h"

namespace manimo::app {
namespace {

using nlohmann::json;

struct QuantitiesArgs {
  std::vector<std::string> inputs;
  std::string at;
  int neighbors = 4;
};

int run_quantities(const QuantitiesArgs& a) {
  const bool space_input = a.inputs.size() == 1 && !has_bvh_extension(a.inputs[0]);
  if (!a.at.empty() && !space_input)
    return fail("quantities: --at takes one space file, not BVH clips");
  if (space_input) {
    auto space = load_space(a.inputs[0]);
    if (!space) return fail(space.error());
    const SpaceQuantities q = measure_space_quantities(*space);
    if (a.at.empty()) {
      for (int i = 0; i < space->clip_count(); ++i) {
        json line = {{"motion", space->clips[i].name}};
        line.update(quantities_json(q.samples[i]));
        print_json_line(line, "quantities");
      }
      return 0;
    }
    auto point = parse_point(a.at);
    if (!point) return fail(point.error());
    if (point->size() != space->dims())
      return fail("--at: the space has " + std::to_string(space->dims()) + " dimensions, got " +
                  std::to_string(point->size()) + " coordinates");
    SynthesisOptions o;
    o.neighbors = a.neighbors;
    auto r = synthesize(*space, *point, o);
    if (!r) return fail(r.error());
    const std::vector<double> at(point->data(), point->data() + point->size());
    json line = {{"motion", a.inputs[0]}, {"point", at}};
    line.update(quantities_json(measure_quantities(r->motion, q.joints, q.options)));
    print_json_line(line, "quantities");
    return 0;
  }
  auto files = expand_bvh_inputs(a.inputs);
  if (!files) return fail(files.error());
  for (const std::string& f : *files) {
    auto bvh = read_bvh(f);
    if (!bvh) return fail(bvh.error());
    const Motion& m = bvh->motion;
    const QuantityJoints joints = quantity_joints_of({&m});
    json line = {{"motion", f}};
    line.update(quantities_json(measure_quantities(m, joints)));
    print_json_line(line, "quantities");
  }
  return 0;
}

}  // namespace

void add_quantities_command(CLI::App& cli, Action& action) {
  auto args = std::make_shared<QuantitiesArgs>();
  CLI::App* c = cli.add_subcommand(
      "quantities",
      "Print the physical quantities (wrist peak and end, foot clearances, root speed, "
      "cadence, turn rate) of clips or of a space's motion, one JSON line each");
  c->add_option("INPUT", args->inputs, "BVH clips or folders, or one space file")->required();
  c->add_option("--at", args->at, "With a space: the point X,Y[,...] to synthesise");
  c->add_option("--neighbors", args->neighbors, "k nearest samples to blend (with --at)")
      ->capture_default_str();
  c->callback([args, &action] { action = [args] { return run_quantities(*args); }; });
}

}  // namespace manimo::app
