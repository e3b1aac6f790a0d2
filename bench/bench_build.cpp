// The reference space build: the 35 Bandai walks with --samples 2000, timed
// in-process per stage (BuildStats). Reading the BVH files is outside the timing here;
// scripts/bench.sh also times the whole `manimo build` command. Reference: the 5 s budget.
// Also the editor's start-up work (budget: the demo spaces ready in under 2 s): building
// the three demo spaces with the demo parameters, and opening built spaces from their files
// (decode_space: what the editor does when the demo cache is warm).
#include <benchmark/benchmark.h>

#include <chrono>
#include <filesystem>

#include "bench/bench_support.h"
#include "core/bvh/bvh.h"
#include "core/space/space_builder.h"
#include "core/space/space_file.h"

namespace manimo::bench {
namespace {

void BM_BuildSpace_BandaiWalks(benchmark::State& state) {
  const std::string dir = bandai_dir();
  if (dir.empty()) return state.SkipWithError(kNoBandai);
  std::vector<SourceClip> clips;
  for (const std::string& f : bvh_files(dir, "_walk_")) {
    auto m = read_bvh_clip(f);
    if (!m) return state.SkipWithError(m.error().c_str());
    clips.push_back({std::filesystem::path(f).stem().string(), f, std::move(m->motion)});
  }
  SpaceParameters p;
  p.samples = int(state.range(0));
  BuildStats sum;
  int samples = 0;
  for (auto _ : state) {
    BuildStats s;
    auto space = build_space(clips, p, {}, nullptr, &s);
    if (!space) return state.SkipWithError(space.error().c_str());
    samples = space->sample_count();
    sum.preprocess_s += s.preprocess_s;
    sum.embed_s += s.embed_s;
    sum.resample_s += s.resample_s;
    sum.reembed_s += s.reembed_s;
    sum.seconds += s.seconds;
  }
  using C = benchmark::Counter;
  state.counters["clips"] = double(clips.size());
  state.counters["samples"] = samples;
  state.counters["preprocess_s"] = C(sum.preprocess_s, C::kAvgIterations);
  state.counters["isomap_clips_s"] = C(sum.embed_s, C::kAvgIterations);
  state.counters["resample_s"] = C(sum.resample_s, C::kAvgIterations);
  state.counters["reembed_s"] = C(sum.reembed_s, C::kAvgIterations);
  state.counters["build_s"] = C(sum.seconds, C::kAvgIterations);
}

// 35: no resampling (preprocessing and the clips' ISOMAP only); 2000: the reference build.
BENCHMARK(BM_BuildSpace_BandaiWalks)
    ->ArgName("samples")
    ->Arg(35)
    ->Arg(2000)
    ->Iterations(3)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MeasureProcessCPUTime();

const char* const kDemoGroups[] = {"grab", "walk", "step_over"};

void BM_BuildDemoSpaces(benchmark::State& state) {
  double sum_s[3] = {0, 0, 0};
  int samples = 0;
  for (auto _ : state) {
    samples = 0;
    for (int g = 0; g < 3; ++g) {
      const auto t0 = std::chrono::steady_clock::now();
      auto space = build_space_from_files(bvh_files(demo_dir(kDemoGroups[g])),
                                          demo_parameters(kDemoGroups[g]));
      if (!space) return state.SkipWithError(space.error().c_str());
      sum_s[g] += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      samples += space->sample_count();
    }
  }
  using C = benchmark::Counter;
  for (int g = 0; g < 3; ++g)
    state.counters[std::string(kDemoGroups[g]) + "_s"] = C(sum_s[g], C::kAvgIterations);
  state.counters["samples"] = samples;
}

// Decoding from memory (the file bytes already read): the checks and the recipe replay.
void load_spaces(benchmark::State& state, const std::vector<const Space*>& spaces) {
  std::vector<std::string> bytes;
  double size = 0;
  for (const Space* s : spaces) {
    bytes.push_back(encode_space(*s));
    size += double(bytes.back().size());
  }
  for (auto _ : state)
    for (const std::string& b : bytes) {
      auto s = decode_space(b, "bench.space");
      if (!s) return state.SkipWithError(s.error().c_str());
      benchmark::DoNotOptimize(s->samples.data());
    }
  state.counters["file_MB"] = size / 1e6;
}

void BM_LoadSpace_Demo(benchmark::State& state) {
  std::vector<const Space*> spaces;
  for (const char* g : kDemoGroups) {
    std::string why;
    const Space* s = demo_space(g, why);
    if (!s) return state.SkipWithError(why.c_str());
    spaces.push_back(s);
  }
  load_spaces(state, spaces);
}

void BM_LoadSpace_BandaiWalks2000(benchmark::State& state) {
  std::string why;
  const Space* s = bandai_walk_space(why);
  if (!s) return state.SkipWithError(why.c_str());
  load_spaces(state, {s});
}

BENCHMARK(BM_BuildDemoSpaces)
    ->Iterations(3)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MeasureProcessCPUTime();
BENCHMARK(BM_LoadSpace_Demo)->Unit(benchmark::kMillisecond)->UseRealTime()->MeasureProcessCPUTime();
BENCHMARK(BM_LoadSpace_BandaiWalks2000)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MeasureProcessCPUTime();

}  // namespace
}  // namespace manimo::bench
