// Synthesis latency per click (and per frame while dragging: the editor synthesises once
// per displayed frame): synthesize() at random points in the bounding box of each space's
// coordinates, every call timed. Spaces: the demo grabs and demo walks with the editor's
// demo parameters, and the 2000-sample Bandai walk space. Reference: the 16.7 ms frame
// budget at 60 fps.
#include <benchmark/benchmark.h>

#include <chrono>
#include <map>
#include <random>

#include "bench/bench_support.h"
#include "core/space/synthesis.h"

namespace manimo::bench {
namespace {

// `reuse`: one SynthesisResult kept across calls (synthesize_into), as a caller that
// synthesises again and again can; otherwise a new result each call (synthesize), as the
// editor's engine does.
void synthesis_latency(benchmark::State& state, const Space* space, const std::string& why,
                       bool reuse = false, const SynthesisOptions& options = {}) {
  if (!space) return state.SkipWithError(why.c_str());
  const Eigen::VectorXd lo = space->coords.colwise().minCoeff(),
                        hi = space->coords.colwise().maxCoeff();
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<double> latency_us;
  SynthesisResult kept;
  for (auto _ : state) {
    Eigen::VectorXd p(space->dims());
    for (int c = 0; c < p.size(); ++c) p[c] = lo[c] + unit(rng) * (hi[c] - lo[c]);
    const auto t0 = std::chrono::steady_clock::now();
    Status done = ok_status();
    if (reuse) {
      done = synthesize_into(*space, p, options, kept);
    } else {
      auto r = synthesize(*space, p, options);
      done = r ? ok_status() : Status(Error{r.error()});
      if (r) benchmark::DoNotOptimize(r->motion.rotations.data());
    }
    const auto t1 = std::chrono::steady_clock::now();
    if (!done) return state.SkipWithError(done.error().c_str());
    benchmark::DoNotOptimize(kept.motion.rotations.data());
    latency_us.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
  }
  state.counters["samples"] = space->sample_count();
  state.counters["frames"] = space->frames;
  state.counters["mean_us"] = mean_of(latency_us);
  state.counters["p50_us"] = percentile(latency_us, 50);
  state.counters["p95_us"] = percentile(latency_us, 95);
}

void BM_Synthesis_DemoGrabs(benchmark::State& state) {
  std::string why;
  const Space* s = demo_space("grab", why);
  synthesis_latency(state, s, why);
}

// The same grab samples blended by eqs. (4)-(5) alone, without the space's kept wrist
// (core/space/effector_blend.h): the difference to DemoGrabs is that pass's cost.
void BM_Synthesis_DemoGrabsEq5Only(benchmark::State& state) {
  std::string why;
  const Space* s = demo_space("grab", why);
  static Space plain;
  if (s && !plain.effector.enabled() && plain.samples.empty()) {
    plain = *s;
    plain.effector = EffectorChain{};
    plain.effector_tracks.clear();
  }
  synthesis_latency(state, s ? &plain : nullptr, why);
}

void BM_Synthesis_DemoWalks(benchmark::State& state) {
  std::string why;
  const Space* s = demo_space("walk", why);
  synthesis_latency(state, s, why);
}

void BM_Synthesis_BandaiWalks2000(benchmark::State& state) {
  std::string why;
  const Space* s = bandai_walk_space(why);
  synthesis_latency(state, s, why);
}

void BM_Synthesis_DemoGrabsReusing(benchmark::State& state) {
  std::string why;
  const Space* s = demo_space("grab", why);
  synthesis_latency(state, s, why, true);
}

void BM_Synthesis_DemoWalksReusing(benchmark::State& state) {
  std::string why;
  const Space* s = demo_space("walk", why);
  synthesis_latency(state, s, why, true);
}

void BM_Synthesis_BandaiWalks2000Reusing(benchmark::State& state) {
  std::string why;
  const Space* s = bandai_walk_space(why);
  synthesis_latency(state, s, why, true);
}

// Synthesis over the clips (--clip-blend, core/space/clip_blend.h) at the wide k it is for:
// 32 samples weighed, the 5 largest clips blended.
void BM_Synthesis_BandaiWalks2000ClipBlend(benchmark::State& state) {
  std::string why;
  const Space* s = bandai_walk_space(why);
  SynthesisOptions wide;
  wide.neighbors = 32;
  wide.clip_blend = 5;
  synthesis_latency(state, s, why, false, wide);
}

void BM_Synthesis_DemoGrabsClipBlend(benchmark::State& state) {
  std::string why;
  const Space* s = demo_space("grab", why);
  SynthesisOptions wide;
  wide.neighbors = 32;
  wide.clip_blend = 5;
  synthesis_latency(state, s, why, false, wide);
}

// How latency grows with the sample count: the demo grabs built with N samples (9 = the clips
// alone, no resampling), CLI defaults otherwise.
void BM_Synthesis_GrabsBySamples(benchmark::State& state) {
  static std::map<int, Result<Space>> spaces;
  const int n = int(state.range(0));
  if (!spaces.count(n)) {
    SpaceParameters p;
    p.cycle = CycleMode::None;
    p.samples = n;
    spaces.emplace(n, build_space_from_files(bvh_files(demo_dir("grab")), p));
  }
  const Result<Space>& s = spaces.at(n);
  synthesis_latency(state, s ? &*s : nullptr, s ? "" : s.error());
}

BENCHMARK(BM_Synthesis_GrabsBySamples)
    ->ArgName("samples")
    ->Arg(9)
    ->Arg(1000)
    ->Arg(3000)
    ->Unit(benchmark::kMicrosecond)
    ->UseRealTime()
    ->MeasureProcessCPUTime();
BENCHMARK(BM_Synthesis_DemoGrabs)
    ->Unit(benchmark::kMicrosecond)
    ->UseRealTime()
    ->MeasureProcessCPUTime();
BENCHMARK(BM_Synthesis_DemoGrabsEq5Only)
    ->Unit(benchmark::kMicrosecond)
    ->UseRealTime()
    ->MeasureProcessCPUTime();
BENCHMARK(BM_Synthesis_DemoWalks)
    ->Unit(benchmark::kMicrosecond)
    ->UseRealTime()
    ->MeasureProcessCPUTime();
BENCHMARK(BM_Synthesis_BandaiWalks2000)
    ->Unit(benchmark::kMicrosecond)
    ->UseRealTime()
    ->MeasureProcessCPUTime();
BENCHMARK(BM_Synthesis_DemoGrabsReusing)
    ->Unit(benchmark::kMicrosecond)
    ->UseRealTime()
    ->MeasureProcessCPUTime();
BENCHMARK(BM_Synthesis_DemoWalksReusing)
    ->Unit(benchmark::kMicrosecond)
    ->UseRealTime()
    ->MeasureProcessCPUTime();
BENCHMARK(BM_Synthesis_BandaiWalks2000Reusing)
    ->Unit(benchmark::kMicrosecond)
    ->UseRealTime()
    ->MeasureProcessCPUTime();
BENCHMARK(BM_Synthesis_BandaiWalks2000ClipBlend)
    ->Unit(benchmark::kMicrosecond)
    ->UseRealTime()
    ->MeasureProcessCPUTime();
BENCHMARK(BM_Synthesis_DemoGrabsClipBlend)
    ->Unit(benchmark::kMicrosecond)
    ->UseRealTime()
    ->MeasureProcessCPUTime();

}  // namespace
}  // namespace manimo::bench
