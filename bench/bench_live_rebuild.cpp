// Live re-embedding (the editor's k, lambda and N sliders; issue 12's budget: under 100 ms
// from the slider change to the new plot on a 500-sample space), timed through the editor's
// own path: editor_live_change starts the job on a worker, the core engine re-embeds from
// the cached distances (core/space/live_reembed.h) and makes the plot's view, and
// editor_poll_live shows it (the space replaced, the synthesis point synthesised again).
// The clock runs from the change to the shown space; the editor polls once a frame, so on
// screen up to one frame (16.7 ms at 60 fps) comes on top. The first change of a space also
// prepares it (its feature distances): `prepare_ms`, not in the timed iterations. Spaces:
// the demo walks (12 clips) and, when ../shared/data/bandai is there, the 35 Bandai walks,
// each built with --samples 500; `full_build_s` is that build, the reference a slider would
// otherwise wait for.
#include <benchmark/benchmark.h>

#include <chrono>
#include <memory>

#include "bench/bench_support.h"
#include "core/space/space_builder.h"
#include "ui/actions/editor_actions.h"
#include "ui/engine/engine_core.h"

namespace manimo::bench {
namespace {

using Clock = std::chrono::steady_clock;

// The slider moved: arg 0 = k (8 <-> 10), 1 = lambda (1.25 <-> 1.0), 2 = N (400 <-> 500).
SpaceParameters moved(const SpaceParameters& built, int slider, long iteration) {
  SpaceParameters p = built;
  const bool odd = iteration % 2 == 1;
  if (slider == 0) p.neighbors = odd ? 10 : 8;
  if (slider == 1) p.lambda = odd ? 1.0 : 1.25;
  if (slider == 2) p.samples = odd ? 500 : 400;
  return p;
}

// Waits for the job and polls, as frames would, until a new space is shown (or it failed).
bool shown(ui::EditorState& state, const ui::Engine& engine, int updates_before) {
  while (ui::editor_live_busy(state)) {
    ui::editor_wait_for_running_jobs(state);
    ui::editor_poll_live(state, engine);
  }
  return state.live.updates > updates_before && state.live.error.empty();
}

void live_rebuild(benchmark::State& state, const std::vector<std::string>& files,
                  const char* skip_why) {
  if (files.empty()) return state.SkipWithError(skip_why);
  SpaceParameters p;
  p.samples = 500;
  p.time_limit_s = 60;  // deterministic: never reached
  const auto t_build = Clock::now();
  BuildStats stats;
  auto built = build_space_from_files(files, p, &stats);
  const double full_build_s = std::chrono::duration<double>(Clock::now() - t_build).count();
  if (!built) return state.SkipWithError(built.error().c_str());
  const int samples = built->sample_count();
  const ui::Engine engine = ui::make_core_engine();
  ui::EditorState editor;
  editor.options.preview_on_open = false;
  editor.spaces.emplace_back();
  editor.spaces[0].view =
      ui::make_space_view(std::make_shared<const Space>(std::move(*built)), "bench");
  ui::editor_set_active_space(editor, engine, 0);
  ui::editor_synthesize_at(editor, engine,
                           {editor.spaces[0].view.points[0].x, editor.spaces[0].view.points[0].y},
                           false);
  const int slider = static_cast<int>(state.range(0));
  // The first change prepares the space: timed apart.
  ui::editor_live_change(editor, engine, moved(p, slider, 1));
  if (!shown(editor, engine, 0)) return state.SkipWithError(editor.live.error.c_str());
  const double prepare_s = editor.live.last_latency_s;
  std::vector<double> latencies;
  long i = 0;
  for (auto _ : state) {
    const int before = editor.live.updates;
    ui::editor_live_change(editor, engine, moved(p, slider, i++));
    if (!shown(editor, engine, before)) return state.SkipWithError(editor.live.error.c_str());
    latencies.push_back(editor.live.last_latency_s);
    state.SetIterationTime(editor.live.last_latency_s);
  }
  state.counters["samples"] = samples;
  state.counters["shown_samples"] = double(editor.spaces[0].view.points.size());
  state.counters["mean_ms"] = 1e3 * mean_of(latencies);
  state.counters["p95_ms"] = 1e3 * percentile(latencies, 95);
  state.counters["prepare_ms"] = 1e3 * prepare_s;
  state.counters["full_build_s"] = full_build_s;
}

void BM_LiveRebuild_DemoWalks500(benchmark::State& state) {
  live_rebuild(state, bvh_files(demo_dir("walk")), "no demo walks");
}

void BM_LiveRebuild_BandaiWalks500(benchmark::State& state) {
  const std::string dir = bandai_dir();
  live_rebuild(state, dir.empty() ? std::vector<std::string>{} : bvh_files(dir, "_walk_"),
               kNoBandai);
}

BENCHMARK(BM_LiveRebuild_DemoWalks500)
    ->ArgName("slider")
    ->DenseRange(0, 2)
    ->Iterations(20)
    ->Unit(benchmark::kMillisecond)
    ->UseManualTime()
    ->MeasureProcessCPUTime();
BENCHMARK(BM_LiveRebuild_BandaiWalks500)
    ->ArgName("slider")
    ->DenseRange(0, 2)
    ->Iterations(20)
    ->Unit(benchmark::kMillisecond)
    ->UseManualTime()
    ->MeasureProcessCPUTime();

}  // namespace
}  // namespace manimo::bench
