// Solving for a wrist target in the shipped demo grab space (assets/demo/spaces/grab.space):
// each iteration solves one target (the 9 sidecar targets, or 50 random targets inside their
// grid, in turn), with and without the --exact correction. Per solve: the thread's CPU time
// (the machine is shared; wall time would measure the other jobs), percentiles, and the
// remaining error. Reference: the 50 ms per solve.
#include <benchmark/benchmark.h>
#include <time.h>

#include <random>

#include "bench/bench_support.h"
#include "core/control/solve.h"
#include "core/control/wrist_correction.h"
#include "core/demo/demo_grab.h"
#include "core/space/space_file.h"

namespace manimo::bench {
namespace {

double thread_cpu_ms() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return t.tv_sec * 1e3 + t.tv_nsec * 1e-6;
}

struct GrabSpace {
  Space space;
  SpaceQuantities quantities;
};

const GrabSpace* grab_space(std::string& why) {
  static GrabSpace g;
  static std::string error;
  static bool loaded = [] {
    auto s = load_space(std::string(MANIMO_SOURCE_DIR) + "/assets/demo/spaces/grab.space");
    if (!s) return error = s.error(), false;
    g.space = std::move(*s);
    g.quantities = measure_space_quantities(g.space);
    return true;
  }();
  why = error;
  return loaded ? &g : nullptr;
}

std::vector<Eigen::Vector3d> targets(bool random) {
  std::vector<Eigen::Vector3d> t;
  if (!random) {
    for (const GrabTarget& g : demo_grab_targets()) t.push_back(g.target_cm);
    return t;
  }
  std::mt19937 rng(7);  // the same 50 as tests/control/test_solve.cpp
  std::uniform_real_distribution<double> x(-50, 10), y(90, 150);
  for (int i = 0; i < 50; ++i) t.emplace_back(x(rng), y(rng), 40);
  return t;
}

void solve_latency(benchmark::State& state, bool random, bool exact) {
  std::string why;
  const GrabSpace* g = grab_space(why);
  if (!g) return state.SkipWithError(why.c_str());
  const std::vector<Eigen::Vector3d> goal = targets(random);
  std::vector<double> cpu_ms, error_cm;
  int evaluations = 0;
  size_t i = 0;
  for (auto _ : state) {
    const Eigen::Vector3d t = goal[i++ % goal.size()];
    const double t0 = thread_cpu_ms();
    auto r = solve_targets(g->space, g->quantities,
                           {QuantityTarget{QuantityId::wrist_end, {t.x(), t.y(), t.z()}, -1}});
    if (!r) return state.SkipWithError(r.error().c_str());
    double error = r->errors[0].error;
    if (exact) {
      auto c = correct_wrist(r->motion, g->quantities.joints, QuantityId::wrist_end, t,
                             g->quantities.options);
      if (!c) return state.SkipWithError(c.error().c_str());
      error = c->error_after_cm;
    }
    cpu_ms.push_back(thread_cpu_ms() - t0);
    error_cm.push_back(error);
    evaluations += r->evaluations;
  }
  state.counters["targets"] = static_cast<double>(goal.size());
  state.counters["cpu_mean_ms"] = mean_of(cpu_ms);
  state.counters["cpu_p50_ms"] = percentile(cpu_ms, 50);
  state.counters["cpu_p95_ms"] = percentile(cpu_ms, 95);
  state.counters["cpu_max_ms"] = percentile(cpu_ms, 100);
  state.counters["error_mean_cm"] = mean_of(error_cm);
  state.counters["error_max_cm"] = percentile(error_cm, 100);
  state.counters["evaluations"] = evaluations / static_cast<double>(cpu_ms.size());
}

void BM_Solve_GrabSidecarTargets(benchmark::State& s) { solve_latency(s, false, false); }
void BM_Solve_GrabRandomTargets(benchmark::State& s) { solve_latency(s, true, false); }
void BM_Solve_GrabRandomTargetsExact(benchmark::State& s) { solve_latency(s, true, true); }

}  // namespace

BENCHMARK(BM_Solve_GrabSidecarTargets)->Iterations(9)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Solve_GrabRandomTargets)->Iterations(50)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Solve_GrabRandomTargetsExact)->Iterations(50)->Unit(benchmark::kMillisecond);

}  // namespace manimo::bench
