// A small synthetic Space for file and synthesis tests (no preprocessing/ISOMAP needed).
#pragma once
#include <stdexcept>

#include "core/space/resample.h"
#include "core/space/space.h"
#include "synthetic_motion.h"

namespace manimo::test {

inline Space synthetic_space(int clips = 6, int target = 60) {
  Space s;
  s.skeleton = chain_skeleton();
  s.frames = 20;
  s.body_root = 1;
  s.parameters.samples = target;
  s.parameters.seed = 9;
  Eigen::MatrixXd coords(clips, 2);
  for (int i = 0; i < clips; ++i) {
    SpaceClip c;
    c.name = "walk_style" + std::to_string(i) + "_001";
    c.file = "/data/" + c.name + ".bvh";
    c.label = "style" + std::to_string(i);
    c.cycle_end = 20;
    s.clips.push_back(c);
    s.samples.push_back(chain_motion(20, 0.05 * i, 1.0 + 0.2 * i, 0.2 + 0.05 * i, 0.1 * i));
    coords.row(i) << std::cos(1.1 * i), std::sin(1.7 * i);
  }
  s.clip_coords = coords;
  ResampleOptions o;
  o.target_samples = target;
  o.seed = 9;
  if (target > clips) {  // else the clips alone (too few to resample: a bare space)
    const Result<ResampleStats> resampled =
        dense_resample(coords, s.samples, s.recipes, s.body_root, o);
    if (!resampled) throw std::runtime_error("synthetic_space: " + resampled.error());
  }
  s.resample_coords = coords;
  s.coords = coords * 2.0;  // stands in for the re-embedding
  s.residual_variance = {0.3, 0.01, 0.005, 0.004, 0.003};
  s.clip_residual_variance = {0.4, 0.02, 0.01, 0.01, 0.01};
  s.neighbors_used = 5;
  s.notes = {"a note"};
  s.max_spacing = max_nearest_spacing(s.coords);
  return s;
}

}  // namespace manimo::test
