// `manimo project` and `manimo synth` end to end, in-process (the command's work after
// start-up: read the space file's bytes, decode, read the clip, project or synthesise,
// write), on the 2000-sample Bandai walk space, each beside the old path in the same run:
//   project: stored projection terms and on-demand replay, against re-running the ISOMAP of
//            every sample (versions 1-3 of the space file);
//   synth:   on-demand replay of the blended samples, against replaying every dense sample.
// Also the agreement of the two projections on leave-one-out clips (one walk of each style
// left out of a space built without it), relative to the space's extent.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <string>

#include "bench/bench_support.h"
#include "core/bvh/clip_file.h"
#include "core/control/projection_refine.h"
#include "core/space/sample_replay.h"
#include "core/space/space_file.h"
#include "core/space/space_projection.h"

namespace manimo::bench {
namespace {

struct WalkFile {
  std::string path, clip;
};

// The walk space written once to a temporary file (what the commands read), and one clip.
const WalkFile* walk_file(std::string& why) {
  static WalkFile file;
  static bool made = false;
  if (made) return file.path.empty() ? nullptr : &file;
  made = true;
  const Space* s = bandai_walk_space(why);
  if (!s) return nullptr;
  const std::string path =
      (std::filesystem::temp_directory_path() / "manimo_bench_walks.space").string();
  if (Status w = save_space(path, *s); !w) {
    why = w.error();
    return nullptr;
  }
  file = {path, bvh_files(bandai_dir(), "_walk_active_001")[0]};
  return &file;
}

SourceClip read_clip(const std::string& path) {
  auto f = read_clip_file(path, ConventionChoice{});
  if (!f) throw std::runtime_error(f.error());  // the bench's own data: a bug, not an input
  SourceClip c;
  c.name = std::filesystem::path(path).stem().string();
  c.file = path;
  c.motion = std::move(f->motion);
  c.convention = f->source;
  return c;
}

void BM_ProjectClip_BandaiWalks2000(benchmark::State& state) {
  // 0: ISOMAP re-run (old files); 1: stored terms; 2: stored terms and the refinement that
  // `manimo project` adds by default (core/control/projection_refine.h).
  const bool stored = state.range(0) >= 1, refine = state.range(0) == 2;
  std::string why;
  const WalkFile* f = walk_file(why);
  if (!f) return state.SkipWithError(why.c_str());
  int compared = 0;
  for (auto _ : state) {
    const std::string bytes = read_whole_file(f->path);
    auto space =
        decode_space(bytes, f->path, stored ? DenseSamples::OnDemand : DenseSamples::Replay);
    if (!space) return state.SkipWithError(space.error().c_str());
    const SourceClip clip = read_clip(f->clip);
    auto projector =
        make_space_projector(*space, stored ? ProjectorSource::Stored : ProjectorSource::Rebuild);
    if (!projector) return state.SkipWithError(projector.error().c_str());
    auto r = project_clip(*space, *projector, clip);
    if (!r) return state.SkipWithError(r.error().c_str());
    benchmark::DoNotOptimize(r->coordinates.data());
    if (refine) {
      auto refined = refine_projected_point(*space, projector->basis, r->feature, r->coordinates);
      if (!refined) return state.SkipWithError(refined.error().c_str());
      benchmark::DoNotOptimize(refined->coordinates.data());
      state.counters["syntheses"] = refined->evaluations;
    }
    compared = r->compared;
  }
  state.counters["compared"] = compared;
}

void BM_SynthEndToEnd_BandaiWalks2000(benchmark::State& state) {
  const bool on_demand = state.range(0) == 1;
  std::string why;
  const WalkFile* f = walk_file(why);
  if (!f) return state.SkipWithError(why.c_str());
  const std::string out =
      (std::filesystem::temp_directory_path() / "manimo_bench_synth.bvh").string();
  for (auto _ : state) {
    const std::string bytes = read_whole_file(f->path);
    auto space =
        decode_space(bytes, f->path, on_demand ? DenseSamples::OnDemand : DenseSamples::Replay);
    if (!space) return state.SkipWithError(space.error().c_str());
    const Eigen::Vector2d at = space->coords.row(space->clip_count() + 100).transpose() * 0.5 +
                               space->coords.row(7).transpose() * 0.5;
    auto r = on_demand ? synthesize_replaying(*space, at) : synthesize(*space, at);
    if (!r) return state.SkipWithError(r.error().c_str());
    if (Status w = write_clip_file(out, r->motion, space->source_convention); !w)
      return state.SkipWithError(w.error().c_str());
  }
  std::remove(out.c_str());
}

// Leave-one-out: the first clip of each of the 7 walk styles is left out of a space built from the
// other 34 (--samples 2000), then projected both ways. Reports the largest and the mean
// distance between the two placements over the space's extent (the bounding-box diagonal).
void BM_ProjectAgreement_BandaiWalks2000(benchmark::State& state) {
  const std::string dir = bandai_dir();
  if (dir.empty()) return state.SkipWithError(kNoBandai);
  const std::vector<std::string> files = bvh_files(dir, "_walk_");
  double worst = 0, sum = 0;
  int count = 0, compared = 0, dense = 0;
  for (auto _ : state) {
    for (const char* style : {"_active_001", "_elderly_001", "_exhausted_001", "_feminine_001",
                              "_masculine_001", "_normal_001", "_youthful_001"}) {
      std::vector<std::string> rest;
      std::string left_out;
      for (const std::string& file : files) {
        if (file.find(style) != std::string::npos) {
          left_out = file;
        } else {
          rest.push_back(file);
        }
      }
      SpaceParameters p;
      p.samples = 2000;
      auto space = build_space_from_files(rest, p);
      if (!space) return state.SkipWithError(space.error().c_str());
      auto a = make_space_projector(*space);
      auto b = make_space_projector(*space, ProjectorSource::Rebuild);
      if (!a || !b) return state.SkipWithError("projector failed");
      const SourceClip clip = read_clip(left_out);
      auto ra = project_clip(*space, *a, clip);
      auto rb = project_clip(*space, *b, clip);
      if (!ra || !rb) return state.SkipWithError("projection failed");
      const double extent =
          (space->coords.colwise().maxCoeff() - space->coords.colwise().minCoeff()).norm();
      const double d = (ra->coordinates - rb->coordinates).norm() / extent;
      worst = std::max(worst, d);
      sum += d;
      ++count;
      compared += ra->compared;
      dense += static_cast<int>(space->recipes.size());
    }
  }
  state.counters["max_rel_diff"] = worst;
  state.counters["mean_rel_diff"] = count ? sum / count : 0;
  state.counters["clips"] = count;
  state.counters["compared_share"] = dense ? double(compared) / dense : 0;
}

BENCHMARK(BM_ProjectClip_BandaiWalks2000)
    ->ArgName("stored")
    ->Arg(2)
    ->Arg(1)
    ->Arg(0)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MeasureProcessCPUTime();
BENCHMARK(BM_SynthEndToEnd_BandaiWalks2000)
    ->ArgName("on_demand")
    ->Arg(1)
    ->Arg(0)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MeasureProcessCPUTime();
BENCHMARK(BM_ProjectAgreement_BandaiWalks2000)
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MeasureProcessCPUTime();

}  // namespace
}  // namespace manimo::bench
