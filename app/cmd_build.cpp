// `manimo build INPUT... -o SPACE [--dims 2] [--neighbors K | --epsilon E] [--samples N]
//  [--lambda 1.0] [--time-limit SECONDS] [--frames L] [--cycle auto|none] [--seed S] [--passes P]
//  [--keep-effector JOINT]`
// Progress and notes go to stderr; the result is one JSON line on stdout.
#include <algorithm>
#include <cmath>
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
#include "core/bvh/clip_inputs.h"
#include "core/space/space_builder.h"
#include "core/space/space_file.h"
#include "core/space/space_limits.h"

namespace manimo::app {
namespace {

// Above this, build says up front what a large build costs.
constexpr int kSamplesWorthAWarning = kMaxExactReembedSamples;

using nlohmann::json;

struct BuildArgs {
  std::vector<std::string> inputs;
  std::string output;
  SpaceParameters p;
  std::string cycle = "auto";
  ConventionArgs convention;
};

int run_build(BuildArgs a) {
  if (a.cycle != "auto" && a.cycle != "none")
    return fail("--cycle must be auto or none (got '" + a.cycle + "')");
  a.p.cycle = a.cycle == "none" ? CycleMode::None : CycleMode::Auto;
  if (auto v = validate_space_parameters(a.p); !v) return fail(v.error());
  if (a.p.samples > kSamplesWorthAWarning) {
    const double n = std::min(a.p.samples, kMaxExactReembedSamples);
    std::fprintf(stderr,
                 "build: warning: --samples %d: a large build takes seconds and hundreds of MB; "
                 "exact ISOMAP "
                 "re-embeds up to %d samples (n x n matrices, %.2f GB there), landmark ISOMAP "
                 "with %d landmarks beyond\n",
                 a.p.samples, kMaxExactReembedSamples, 2.0 * n * n * 8 / 1e9, kReembedLandmarks);
  }
  // Checked now, not after the build: a wrong -o fails at once.
  if (auto w = check_writable_target(a.output); !w) return fail(w.error());
  auto files = expand_bvh_inputs(a.inputs);
  if (!files) return fail(files.error());
  std::fprintf(stderr, "build: reading %zu files\n", files->size());
  auto clips = read_clips(*files, a.convention, "build");
  if (!clips) return fail(clips.error());
  std::string last_stage;
  int last_percent = -10;
  auto progress = [&](double f, const std::string& stage) {
    const int percent = static_cast<int>(std::floor(100.0 * f));
    if (stage != last_stage || percent >= last_percent + 10) {
      std::fprintf(stderr, "build: %3d%% %s\n", percent, stage.c_str());
      last_stage = stage;
      last_percent = percent;
    }
  };
  BuildStats stats;
  // Only saved: the dense samples' motions are never made (the file holds their recipes).
  auto space = build_space(*clips, a.p, progress, nullptr, &stats, DenseSamples::OnDemand);
  if (!space) return fail(space.error());
  for (const std::string& n : space->notes) std::fprintf(stderr, "build: note: %s\n", n.c_str());
  if (auto saved = save_space(a.output, *space); !saved) return fail(saved.error());
  std::fprintf(
      stderr,
      "build: wrote %s: %d clips, %d samples, %d frames (preprocess %.2f s, ISOMAP %.2f s, "
      "resampling %.2f s, re-embedding %.2f s)\n",
      a.output.c_str(), space->clip_count(), space->sample_count(), space->frames,
      stats.preprocess_s, stats.embed_s, stats.resample_s, stats.reembed_s);
  json out = {{"space", a.output},
              {"clips", space->clip_count()},
              {"samples", space->sample_count()},
              {"dims", space->dims()},
              {"frames", space->frames},
              {"fps", display_fps(space->frame_time_s)},
              {"neighbors", space->neighbors_used},
              {"residual_variance", space->residual_variance},
              {"clip_residual_variance", space->clip_residual_variance},
              {"seconds", stats.seconds},
              {"resampling",
               {{"candidates", stats.candidates},
                {"threshold", stats.threshold},
                {"initial_threshold", stats.initial_threshold},
                {"threshold_shrinks", stats.shrinks},
                {"hit_time_limit", stats.hit_time_limit},
                {"stalled", stats.stalled},
                {"seconds", stats.resample_s}}},
              {"notes", space->notes}};
  print_json_line(out, "build");
  return 0;
}

}  // namespace

void add_build_command(CLI::App& cli, Action& action) {
  auto args = std::make_shared<BuildArgs>();
  args->p.samples = 1000;
  args->p.time_limit_s = 10.0;
  CLI::App* c =
      cli.add_subcommand("build", "Build a semantic space from BVH clips of one motion type");
  c->add_option("INPUT", args->inputs, "BVH files or folders of them")->required();
  c->add_option("-o,--output", args->output, "The space file to write")->required();
  c->add_option("--dims", args->p.dims, "Dimensions of the space")->capture_default_str();
  // Combinations and ranges are checked by run_build, so every error is one line, exit 1.
  c->add_option("--neighbors", args->p.neighbors,
                "k of the ISOMAP k-NN graph (default: from the set size)");
  c->add_option("--epsilon", args->p.epsilon,
                "Radius of an epsilon-ball ISOMAP graph instead of k-NN");
  c->add_option("--samples", args->p.samples,
                "Total samples after dense resampling (<= clip count: none)")
      ->capture_default_str();
  c->add_option("--lambda", args->p.lambda, "Eq. (3) spacing factor, 0.5 to 3")
      ->capture_default_str();
  c->add_option("--time-limit", args->p.time_limit_s, "Resampling time limit in seconds")
      ->capture_default_str();
  c->add_option("--frames", args->p.frames, "Common clip length L (default: the reference clip's)");
  c->add_option("--cycle", args->cycle, "Cut one cycle per clip (auto) or keep clips whole (none)")
      ->capture_default_str();
  c->add_option("--seed", args->p.seed, "Random seed of the resampling")->capture_default_str();
  c->add_option("--passes", args->p.passes, "Resampling passes (re-embedding between them)")
      ->capture_default_str();
  c->add_option("--keep-effector", args->p.keep_effector,
                "Blends keep this joint (e.g. RightHand) on its sources' blended path "
                "(two-bone IK on its limb; docs/control.md)");
  add_convention_options(c, args->convention);
  c->callback([args, &action] { action = [args] { return run_build(*args); }; });
}

}  // namespace manimo::app
