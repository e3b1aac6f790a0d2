// The --bench-frames workload's skeletons: two walking characters (a demo walk clip played
// as the synthesised colour and, half a cycle later and beside it, as the preview colour)
// with root and wrist trails. Added to the editor's request when it draws fewer than two,
// because the benchmark space (ui::make_benchmark_space) has points but no motions.
#pragma once
#include <string>
#include <vector>

#include "core/base/result.h"
#include "core/motion/motion.h"
#include "render/scene/scene.h"

namespace manimo::app {

struct BenchScene {
  Motion motion;
  std::vector<bool> floating;  // core translating_joints of motion, computed once at load
  double time_s = 0;
};

Result<BenchScene> load_bench_scene(const std::string& bvh_path);
// Advances by dt_s and appends the two skeletons and their trails to `view`.
void bench_scene_fill(BenchScene& scene, double dt_s, render::ViewRequest& view);

}  // namespace manimo::app
