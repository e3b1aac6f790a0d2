// Pairwise feature distances and ISOMAP at n = 35 (the preprocessed Bandai walks) and at
// n ~ 2000 (every sample of the walk space `manimo build --samples 2000` makes). With
// $MANIMO_BENCH_OUT set, each size's feature matrix, distance matrix and k are written
// there so bench/sklearn_reference.py can time scikit-learn / SciPy / NumPy on exactly the
// same input (scripts/bench.sh does this and prints the ratios).
#include <benchmark/benchmark.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "bench/bench_support.h"
#include "core/base/atomic_file.h"
#include "core/bvh/bvh.h"
#include "core/embed/features.h"
#include "core/embed/isomap.h"
#include "core/space/space_builder.h"

namespace manimo::bench {
namespace {

namespace fs = std::filesystem;

struct IsomapInput {
  std::string why;  // non-empty: unavailable
  Eigen::MatrixXd features, distances;
  int neighbors = 0;  // k, as the engine chose it
};

void export_for_reference(const std::string& tag, const IsomapInput& in) {
  const std::string dir = reference_dir();
  if (dir.empty()) return;
  write_npy(dir + "/features_" + tag + ".npy", in.features);
  write_npy(dir + "/distances_" + tag + ".npy", in.distances);
  nlohmann::json meta = {{"n", in.distances.rows()},
                         {"feature_size", in.features.cols()},
                         {"neighbors", in.neighbors},
                         {"dims", 2}};
  write_file_atomically(dir + "/isomap_" + tag + ".json", meta.dump() + "\n");
}

const IsomapInput& walks35() {
  static const IsomapInput in = [] {
    IsomapInput r;
    auto unavailable = [&r](const std::string& why) {
      r.why = why;
      return r;
    };
    const std::string dir = bandai_dir();
    if (dir.empty()) return unavailable(kNoBandai);
    std::vector<SourceClip> clips;
    for (const std::string& f : bvh_files(dir, "_walk_")) {
      auto m = read_bvh_clip(f);
      if (!m) return unavailable(m.error());
      clips.push_back({fs::path(f).stem().string(), f, std::move(m->motion)});
    }
    auto set = preprocess(clips, PreprocessOptions{});
    if (!set) return unavailable(set.error());
    r.features = feature_matrix(*set);
    r.distances = pairwise_distances(r.features);
    auto iso = isomap(r.distances, IsomapOptions{});
    if (!iso) return unavailable(iso.error());
    r.neighbors = iso->neighbors_used;
    export_for_reference("n35", r);
    return r;
  }();
  return in;
}

const IsomapInput& walk_space_samples() {
  static const IsomapInput in = [] {
    IsomapInput r;
    const Space* space = bandai_walk_space(r.why);
    if (!space) return r;
    r.features = feature_matrix(motion_pointers(space->samples), space_feature_basis(*space));
    r.distances = pairwise_distances(r.features);
    r.neighbors = space->neighbors_used;
    export_for_reference("n" + std::to_string(r.distances.rows()), r);
    return r;
  }();
  return in;
}

const IsomapInput& input_for(int which) { return which == 0 ? walks35() : walk_space_samples(); }

void BM_PairwiseDistances(benchmark::State& state) {
  const IsomapInput& in = input_for(int(state.range(0)));
  if (!in.why.empty()) return state.SkipWithError(in.why.c_str());
  for (auto _ : state) {
    Eigen::MatrixXd d = pairwise_distances(in.features);
    benchmark::DoNotOptimize(d.data());
  }
  state.counters["n"] = double(in.features.rows());
  state.counters["feature_size"] = double(in.features.cols());
}

void BM_Isomap(benchmark::State& state) {
  const IsomapInput& in = input_for(int(state.range(0)));
  if (!in.why.empty()) return state.SkipWithError(in.why.c_str());
  IsomapOptions options;
  options.neighbors = in.neighbors;
  for (auto _ : state) {
    auto r = isomap(in.distances, options);
    if (!r) return state.SkipWithError(r.error().c_str());
    benchmark::DoNotOptimize(r->coords.data());
  }
  state.counters["n"] = double(in.distances.rows());
  state.counters["k"] = double(in.neighbors);
}

// Argument 0: the 35 walks; 1: the ~2000 samples of the built walk space.
BENCHMARK(BM_PairwiseDistances)
    ->ArgName("set")
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MeasureProcessCPUTime();
BENCHMARK(BM_Isomap)
    ->ArgName("set")
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MeasureProcessCPUTime();

}  // namespace
}  // namespace manimo::bench
