// BVH parse of all 92 Bandai clips (in memory, so disk speed does not count): core/bvh/bvh.h's
// parse_bvh against the naive iostream reference (naive_bvh_parser.h), and read_bvh from
// disk (page cache) for the whole path a user waits on.
#include <benchmark/benchmark.h>

#include <cmath>

#include "bench/bench_support.h"
#include "bench/naive_bvh_parser.h"
#include "core/bvh/bvh.h"

namespace manimo::bench {
namespace {

struct BandaiTexts {
  std::vector<std::string> paths, texts;
  double bytes = 0, frames = 0;
};

// Loaded once; empty when the data is absent.
const BandaiTexts& bandai_texts() {
  static const BandaiTexts t = [] {
    BandaiTexts r;
    const std::string dir = bandai_dir();
    if (dir.empty()) return r;
    for (const std::string& p : bvh_files(dir)) {
      r.paths.push_back(p);
      r.texts.push_back(read_whole_file(p));
      r.bytes += double(r.texts.back().size());
      auto m = parse_bvh(r.texts.back(), p);
      if (m) r.frames += m->motion.frame_count;
    }
    return r;
  }();
  return t;
}

// The reference must do the same work: same skeleton sizes, same rotations and translations.
std::string naive_differs(const BandaiTexts& t) {
  for (size_t i = 0; i < t.texts.size(); ++i) {
    auto a = parse_bvh(t.texts[i], t.paths[i]);
    auto b = parse_bvh_naive(t.texts[i]);
    if (!a || !b) return t.paths[i] + ": " + (a ? b.error() : a.error());
    const Motion &x = a->motion, &y = *b;
    if (x.frame_count != y.frame_count || x.joint_count() != y.joint_count())
      return t.paths[i] + ": sizes differ";
    for (size_t k = 0; k < x.rotations.size(); ++k)
      if (std::abs(std::abs(x.rotations[k].dot(y.rotations[k])) - 1.0) > 1e-12 ||
          (x.translations[k] - y.translations[k]).norm() > 1e-9)
        return t.paths[i] + ": naive parse differs from parse_bvh";
  }
  return "";
}

void set_counters(benchmark::State& state, const BandaiTexts& t) {
  state.SetBytesProcessed(int64_t(state.iterations() * t.bytes));
  state.counters["files"] = double(t.texts.size());
  state.counters["frames_per_s"] =
      benchmark::Counter(t.frames * double(state.iterations()), benchmark::Counter::kIsRate);
}

void BM_BvhParse_Manimo(benchmark::State& state) {
  const BandaiTexts& t = bandai_texts();
  if (t.texts.empty()) return state.SkipWithError(kNoBandai);
  for (auto _ : state)
    for (size_t i = 0; i < t.texts.size(); ++i) {
      auto r = parse_bvh(t.texts[i], t.paths[i]);
      if (!r) return state.SkipWithError(r.error().c_str());
      benchmark::DoNotOptimize(r->motion.rotations.data());
    }
  set_counters(state, t);
}

void BM_BvhParse_NaiveIostream(benchmark::State& state) {
  const BandaiTexts& t = bandai_texts();
  if (t.texts.empty()) return state.SkipWithError(kNoBandai);
  static const std::string differs = naive_differs(t);
  if (!differs.empty()) return state.SkipWithError(differs.c_str());
  for (auto _ : state)
    for (const std::string& text : t.texts) {
      auto r = parse_bvh_naive(text);
      if (!r) return state.SkipWithError(r.error().c_str());
      benchmark::DoNotOptimize(r->rotations.data());
    }
  set_counters(state, t);
}

void BM_BvhRead_Manimo(benchmark::State& state) {
  const BandaiTexts& t = bandai_texts();
  if (t.texts.empty()) return state.SkipWithError(kNoBandai);
  for (auto _ : state)
    for (const std::string& p : t.paths) {
      auto r = read_bvh(p);
      if (!r) return state.SkipWithError(r.error().c_str());
      benchmark::DoNotOptimize(r->motion.rotations.data());
    }
  set_counters(state, t);
}

BENCHMARK(BM_BvhParse_Manimo)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MeasureProcessCPUTime();
BENCHMARK(BM_BvhParse_NaiveIostream)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MeasureProcessCPUTime();
BENCHMARK(BM_BvhRead_Manimo)->Unit(benchmark::kMillisecond)->UseRealTime()->MeasureProcessCPUTime();

}  // namespace
}  // namespace manimo::bench
