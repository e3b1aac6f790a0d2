// manimo strip SPACE --from X,Y --to X,Y --count N -o DIR [--neighbors K]
// Synthesises N motions evenly along the line (both ends included), writes them as
// DIR/strip_00.bvh, DIR/strip_01.bvh, ... and prints one JSON line per motion: its file,
// point and quantities (the paper's Figs. 9-11 are such strips).
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "app/cli_support.h"
#include "app/commands.h"
#include "app/json_output.h"
#include "app/quantity_json.h"
#include "core/bvh/bvh.h"
#include "core/control/semantic_directions.h"
#include "core/control/space_quantities.h"
#include "core/space/space_file.h"
#include "core/space/synthesis.h"

namespace manimo::app {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

struct StripArgs {
  std::string space, from, to, output;
  int count = 5;
  int neighbors = 4;
};

int run_strip(const StripArgs& a) {
  if (a.count < 1 || a.count > 1000)
    return fail("--count must be 1 to 1000 (got " + std::to_string(a.count) + ")");
  if (a.neighbors < 1)
    return fail("--neighbors must be at least 1 (got " + std::to_string(a.neighbors) + ")");
  auto from = parse_point(a.from);
  if (!from) return fail("--from" + from.error().substr(from.error().find(':')));
  auto to = parse_point(a.to);
  if (!to) return fail("--to" + to.error().substr(to.error().find(':')));
  auto space = load_space(a.space);
  if (!space) return fail(space.error());
  for (const auto* p : {&*from, &*to})
    if (p->size() != space->dims())
      return fail("--from/--to: the space has " + std::to_string(space->dims()) +
                  " dimensions, got " + std::to_string(p->size()) + " coordinates");
  std::error_code ec;
  fs::create_directories(a.output, ec);
  if (ec) return fail(a.output + ": cannot create the folder (" + ec.message() + ")");
  const SpaceQuantities q = measure_space_quantities(*space);
  SynthesisOptions o;
  o.neighbors = a.neighbors;
  const auto points = strip_points(*from, *to, a.count);
  for (size_t i = 0; i < points.size(); ++i) {
    auto r = synthesize(*space, points[i], o);
    if (!r) return fail(r.error());
    char name[32];
    std::snprintf(name, sizeof name, "strip_%02zu.bvh", i);
    const std::string file = (fs::path(a.output) / name).string();
    if (auto w = write_bvh(file, r->motion); !w) return fail(w.error());
    const std::vector<double> p(points[i].data(), points[i].data() + points[i].size());
    json line = {{"file", file}, {"point", p}, {"outside", r->outside_data}};
    line.update(quantities_json(measure_quantities(r->motion, q.joints, q.options)));
    print_json_line(line, "strip");
  }
  return 0;
}

}  // namespace

void add_strip_command(CLI::App& cli, Action& action) {
  auto args = std::make_shared<StripArgs>();
  CLI::App* c = cli.add_subcommand(
      "strip", "Synthesise N motions along a line of a space and write them to a folder");
  c->add_option("SPACE", args->space, "The space file")->required();
  c->add_option("--from", args->from, "The line's first point X,Y[,...]")->required();
  c->add_option("--to", args->to, "The line's last point X,Y[,...]")->required();
  c->add_option("--count", args->count, "How many motions (both ends included)")
      ->capture_default_str();
  c->add_option("-o,--output", args->output, "The folder to write strip_NN.bvh into")->required();
  c->add_option("--neighbors", args->neighbors, "k nearest samples to blend")
      ->capture_default_str();
  c->callback([args, &action] { action = [args] { return run_strip(*args); }; });
}

}  // namespace manimo::app
