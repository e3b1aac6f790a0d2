// manimo eval CLIPS... [--holdout CLIPS...] [--leave-one-out] [--samples N] [--json]
//             [--neighbors K] [--synth-neighbors K] [--clip-blend M] [--dims D] [--seed S]
//             [--no-refine]
//             [--report FILE.json] [--chart FILE.png]
// Builds the space(s), measures (core/eval/evaluation.h), writes the JSON report and the
// PNG chart, and prints a summary (or, with --json, the report) on stdout. Progress goes to
// stderr; errors are one line on stderr with exit code 1.
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "app/commands.h"
#include "app/json_output.h"
#include "core/base/atomic_file.h"
#include "core/bvh/clip_inputs.h"
#include "core/eval/eval_chart.h"
#include "core/eval/eval_report.h"
#include "core/eval/evaluation.h"
#include "core/space/space_builder.h"

namespace manimo::app {
namespace {

struct EvalArgs {
  std::vector<std::string> inputs, holdout;
  EvalOptions options;
  std::string cycle = "auto";
  std::string report = "eval.json", chart = "eval.png";
  bool json = false;
};

int fail(const std::string& message) {
  std::fprintf(stderr, "%s\n", message.c_str());
  return 1;
}

Result<std::vector<SourceClip>> read_inputs(const std::vector<std::string>& inputs) {
  auto files = expand_bvh_inputs(inputs);
  if (!files) return Error{files.error()};
  std::vector<std::string> warnings;
  auto clips = read_source_clips(*files, warnings);
  for (const std::string& w : warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
  return clips;
}

int run_eval(EvalArgs a) {
  if (a.cycle != "auto" && a.cycle != "none")
    return fail("--cycle must be auto or none (got '" + a.cycle + "')");
  a.options.parameters.cycle = a.cycle == "none" ? CycleMode::None : CycleMode::Auto;
  if (auto v = validate_space_parameters(a.options.parameters); !v) return fail(v.error());
  if (a.options.clip_blend < 0)
    return fail("--clip-blend must be at least 0 (got " + std::to_string(a.options.clip_blend) +
                ")");
  if (a.options.synthesis_neighbors < 1)
    return fail("--synth-neighbors must be at least 1 (got " +
                std::to_string(a.options.synthesis_neighbors) + ")");
  if (a.holdout.empty() && !a.options.leave_one_out)
    return fail("eval: give held-out clips (--holdout CLIPS...) or --leave-one-out");
  auto clips = read_inputs(a.inputs);
  if (!clips) return fail(clips.error());
  std::vector<SourceClip> holdout;
  if (!a.holdout.empty()) {
    auto h = read_inputs(a.holdout);
    if (!h) return fail(h.error());
    holdout = std::move(*h);
  }
  std::string last_stage;
  auto progress = [&](double f, const std::string& stage) {
    if (stage == last_stage) return;
    std::fprintf(stderr, "eval: %3d%% %s\n", static_cast<int>(100.0 * f), stage.c_str());
    last_stage = stage;
  };
  auto report = evaluate(*clips, holdout, a.options, progress);
  if (!report) return fail(report.error());
  const nlohmann::json json = eval_report_json(*report);
  if (auto w = write_file_atomically(a.report, json.dump(2) + "\n"); !w) return fail(w.error());
  if (auto w = write_error_chart(a.chart, *report); !w) return fail(w.error());
  std::fprintf(stderr, "eval: wrote %s and %s\n", a.report.c_str(), a.chart.c_str());
  if (a.json)
    print_json_line(json, "eval");
  else
    std::printf("%s", eval_summary_text(*report).c_str());
  return 0;
}

}  // namespace

void add_eval_command(CLI::App& cli, Action& action) {
  auto args = std::make_shared<EvalArgs>();
  args->options.parameters.samples = 1000;
  args->options.parameters.time_limit_s = 10.0;
  CLI::App* c = cli.add_subcommand(
      "eval",
      "Measure a space on held-out clips: synthesis against the nearest clip, the nearest "
      "sample and the space without resampling; jitter, warp rate, skating, seams");
  c->add_option("CLIPS", args->inputs, "BVH files or folders the space is built from")->required();
  c->add_option("--holdout", args->holdout, "BVH clips (or folders) to hold out and project");
  c->add_flag("--leave-one-out", args->options.leave_one_out,
              "Hold out each clip in turn from a space of the others");
  c->add_option("--samples", args->options.parameters.samples,
                "Total samples after dense resampling (<= clip count: none)")
      ->capture_default_str();
  c->add_option("--dims", args->options.parameters.dims, "Dimensions of the space")
      ->capture_default_str();
  c->add_option("--neighbors", args->options.parameters.neighbors,
                "k of the ISOMAP k-NN graph (default: from the set size)");
  c->add_option("--synth-neighbors", args->options.synthesis_neighbors,
                "k nearest samples blended by synthesis")
      ->capture_default_str();
  c->add_option("--clip-blend", args->options.clip_blend,
                "Synthesise by blending the M clips with the largest expanded weights (0: the "
                "samples, as the paper)")
      ->capture_default_str();
  c->add_option("--seed", args->options.parameters.seed, "Random seed of the resampling")
      ->capture_default_str();
  c->add_flag("!--no-refine", args->options.refine_projection,
              "Synthesise at the ISOMAP point of each held-out clip, not at the point refined to "
              "where synthesis is nearest the clip (as manimo project --no-refine)");
  c->add_option("--lambda", args->options.parameters.lambda,
                "Resampling threshold scale of eq. (3), as build's")
      ->capture_default_str();
  c->add_option("--passes", args->options.parameters.passes,
                "Resampling passes, the set re-embedded between them, as build's")
      ->capture_default_str();
  c->add_option("--cycle", args->cycle, "Cut one cycle per clip (auto) or keep clips whole (none)")
      ->capture_default_str();
  c->add_option("--report", args->report, "The JSON report to write")->capture_default_str();
  c->add_option("--chart", args->chart, "The PNG chart to write")->capture_default_str();
  c->add_flag("--json", args->json, "Print the JSON report on stdout instead of the summary");
  c->callback([args, &action] { action = [args] { return run_eval(*args); }; });
}

}  // namespace manimo::app
