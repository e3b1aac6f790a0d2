// `manimo reembed SPACE -o OUT [--neighbors K | --epsilon E] [--lambda L] [--samples N]`
// The editor's live sliders on the command line (core/space/live_reembed.h): the space
// embedded again with another k, epsilon, lambda or sample count from the samples its build
// made; options left out keep the space's values. One JSON line on stdout.
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "app/cli_support.h"
#include "app/commands.h"
#include "app/json_output.h"
#include "core/base/output_path.h"
#include "core/space/live_reembed.h"
#include "core/space/space_file.h"

namespace manimo::app {
namespace {

using nlohmann::json;

struct ReembedArgs {
  std::string space, output;
  int neighbors = 0, samples = 0;
  double epsilon = 0, lambda = 1;
  CLI::Option *neighbors_set = nullptr, *epsilon_set = nullptr, *lambda_set = nullptr,
              *samples_set = nullptr;
};

int run_reembed(const ReembedArgs& a) {
  if (a.neighbors_set->count() && a.epsilon_set->count())
    return fail("give either --neighbors or --epsilon, not both");
  if (auto w = check_writable_target(a.output); !w) return fail(w.error());
  auto loaded = load_space(a.space);
  if (!loaded) return fail(loaded.error());
  auto base = std::make_shared<const Space>(std::move(*loaded));
  SpaceParameters p = base->parameters;
  if (a.neighbors_set->count()) p.neighbors = a.neighbors, p.epsilon = 0;
  if (a.epsilon_set->count()) p.epsilon = a.epsilon, p.neighbors = 0;
  if (a.lambda_set->count()) p.lambda = a.lambda;
  if (a.samples_set->count()) p.samples = a.samples;
  auto live = prepare_live_space(base);
  if (!live) return fail(a.space + ": " + live.error());
  LiveStats stats;
  auto space = live_reembed(*live, p, nullptr, &stats);
  if (!space) return fail(a.space + ": " + space.error());
  for (const std::string& n : space->notes) std::fprintf(stderr, "reembed: note: %s\n", n.c_str());
  if (auto saved = save_space(a.output, *space); !saved) return fail(saved.error());
  json out = {
      {"space", a.output},
      {"from", a.space},
      {"clips", space->clip_count()},
      {"samples", space->sample_count()},
      {"dense_kept", stats.kept},
      {"dense_made", stats.available},
      {"neighbors", space->neighbors_used},
      {"lambda", p.lambda},
      {"threshold", stats.threshold},
      {"residual_variance", space->residual_variance},
      {"prepare_s", live->prepare_s},
      {"reembed_s", stats.seconds},
      {"stages_s",
       {{"select", stats.select_s}, {"isomap", stats.isomap_s}, {"coverage", stats.coverage_s}}},
      {"notes", space->notes}};
  print_json_line(out, "reembed");
  return 0;
}

}  // namespace

void add_reembed_command(CLI::App& cli, Action& action) {
  auto args = std::make_shared<ReembedArgs>();
  CLI::App* c = cli.add_subcommand("reembed",
                                   "Embed a built space again with another k, epsilon, lambda or "
                                   "sample count, from its samples");
  c->add_option("SPACE", args->space, "The space file")->required();
  c->add_option("-o,--output", args->output, "The space file to write")->required();
  args->neighbors_set =
      c->add_option("--neighbors", args->neighbors, "k of the ISOMAP k-NN graphs (0: automatic)");
  args->epsilon_set =
      c->add_option("--epsilon", args->epsilon, "Radius of epsilon-ball ISOMAP graphs instead");
  args->lambda_set = c->add_option("--lambda", args->lambda,
                                   "Eq. (3) spacing factor, 0.5 to 3 (re-filters the samples)");
  args->samples_set =
      c->add_option("--samples", args->samples, "Total samples N (re-filters the samples)");
  c->callback([args, &action] { action = [args] { return run_reembed(*args); }; });
}

}  // namespace manimo::app
