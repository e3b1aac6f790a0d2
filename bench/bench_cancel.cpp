// How soon a build stops after Cancel, in each stage: the 35 Bandai walks with --samples
// 5000 (the editor's rebuild that sat at "63 % ISOMAP of the dense samples" for ~30 s). The
// progress callback sets the cancel flag the first time the stage is reported; the figures
// are the wall and process CPU time from then until build_space returns (budget: 0.5 s).
#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <thread>

#include "bench/bench_support.h"
#include "core/bvh/bvh.h"
#include "core/space/space_builder.h"

namespace manimo::bench {
namespace {

double process_cpu_s() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_utime.tv_sec + u.ru_stime.tv_sec + 1e-6 * (u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

const char* const kStages[] = {"finding cycles", "time warping", "ISOMAP of the clips",
                               "dense resampling", "ISOMAP of the dense samples"};

void BM_CancelLatency(benchmark::State& state) {
  const std::string dir = bandai_dir();
  if (dir.empty()) return state.SkipWithError(kNoBandai);
  std::vector<SourceClip> clips;
  for (const std::string& f : bvh_files(dir, "_walk_")) {
    auto m = read_bvh_clip(f);
    if (!m) return state.SkipWithError(m.error().c_str());
    clips.push_back({std::filesystem::path(f).stem().string(), f, std::move(m->motion)});
  }
  const std::string stage = kStages[state.range(0)];
  state.SetLabel(stage);
  SpaceParameters p;
  p.samples = 5000;
  p.time_limit_s = 60;  // the sample count, not the time limit, ends resampling
  double wall = 0, cpu = 0;
  for (auto _ : state) {
    std::atomic<bool> cancel{false};
    std::chrono::steady_clock::time_point at;
    double cpu_at = 0;
    auto progress = [&](double, const std::string& s) {
      if (!cancel && s == stage) {
        at = std::chrono::steady_clock::now();
        cpu_at = process_cpu_s();
        cancel = true;
      }
    };
    auto space = build_space(clips, p, progress, &cancel);
    if (!cancel) return state.SkipWithError(("stage never reported: " + stage).c_str());
    if (space) return state.SkipWithError("the build finished despite the cancel");
    wall += std::chrono::duration<double>(std::chrono::steady_clock::now() - at).count();
    cpu += process_cpu_s() - cpu_at;
  }
  using C = benchmark::Counter;
  state.counters["cancel_wall_s"] = C(wall, C::kAvgIterations);
  state.counters["cancel_cpu_s"] = C(cpu, C::kAvgIterations);
}

BENCHMARK(BM_CancelLatency)->DenseRange(0, 4)->Iterations(3)->Unit(benchmark::kMillisecond);

// Cancel part-way through the dense re-embedding (features, distances, graph, geodesics,
// MDS), `delay_ms` after its stage began: the flag is set by another thread, as the editor's
// Cancel button does.
void BM_CancelDuringDenseIsomap(benchmark::State& state) {
  const std::string dir = bandai_dir();
  if (dir.empty()) return state.SkipWithError(kNoBandai);
  std::vector<SourceClip> clips;
  for (const std::string& f : bvh_files(dir, "_walk_")) {
    auto m = read_bvh_clip(f);
    if (!m) return state.SkipWithError(m.error().c_str());
    clips.push_back({std::filesystem::path(f).stem().string(), f, std::move(m->motion)});
  }
  SpaceParameters p;
  p.samples = 5000;
  p.time_limit_s = 60;
  const auto delay = std::chrono::milliseconds(state.range(0));
  double wall = 0, cpu = 0;
  int finished_first = 0;
  for (auto _ : state) {
    std::atomic<bool> cancel{false};
    std::chrono::steady_clock::time_point at;
    double cpu_at = 0;
    std::thread timer;
    auto progress = [&](double, const std::string& s) {
      if (s == "ISOMAP of the dense samples" && !timer.joinable())
        timer = std::thread([&] {
          std::this_thread::sleep_for(delay);
          at = std::chrono::steady_clock::now();
          cpu_at = process_cpu_s();
          cancel = true;
        });
    };
    auto space = build_space(clips, p, progress, &cancel);
    const auto end = std::chrono::steady_clock::now();
    const double cpu_end = process_cpu_s();
    if (timer.joinable()) timer.join();
    if (space) {  // the stage ended before the delay: no latency to measure
      ++finished_first;
      continue;
    }
    wall += std::chrono::duration<double>(end - at).count();
    cpu += cpu_end - cpu_at;
  }
  const int measured = std::max(1, int(state.iterations()) - finished_first);
  state.counters["cancel_wall_s"] = wall / measured;
  state.counters["cancel_cpu_s"] = cpu / measured;
  state.counters["finished_before_cancel"] = finished_first;
}

BENCHMARK(BM_CancelDuringDenseIsomap)
    ->Arg(250)
    ->Arg(750)
    ->Arg(1250)
    ->Arg(1750)
    ->Iterations(2)
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace manimo::bench
