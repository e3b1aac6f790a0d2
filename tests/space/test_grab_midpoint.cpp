// The paper's Fig. 5 claim on the demo grabs: synthesising at the midpoint between two
// neighbouring samples puts the right wrist's end position between theirs, and dense
// resampling makes this more precise. Error = distance from the synthesised RightHand end
// position (last frame) to the midpoint of the two samples' end positions. Default
// synthesis (k = 4), space without resampling (9 clips) against 1000 samples.
//  (1) The 12 neighbour pairs of the 3x3 grid of source clips, at the midpoint of the two
//      clips in each space: the dense space is asserted more precise, and within 0.5 cm of
//      the floor any rotation blend has here (the exact 50/50 blend of the two clips misses
//      the midpoint of their wrist ends by 2.7 cm: rotations do not blend linearly in the
//      end effector).
//  (2) Each sample with its nearest neighbour in the space: asserted between, and more
//      precise in the dense space (its neighbours are closer, too).
#include <doctest/doctest.h>

#include <chrono>
#include <cstdio>
#include <filesystem>

#include "core/bvh/bvh.h"
#include "core/motion/kinematics.h"
#include "core/motion/motion_blend.h"
#include "core/space/space_builder.h"
#include "core/space/synthesis.h"
#include "read_clips.h"
#include "synthetic_motion.h"
#include "test_support.h"

using namespace manimo;
using namespace manimo::test;
namespace fs = std::filesystem;

namespace {

std::vector<SourceClip> demo_grabs() { return read_demo_clips("grab"); }

Eigen::Vector3d wrist_end(const Motion& m) {
  const int j = m.skeleton().find("RightHand");
  REQUIRE(j >= 0);
  return forward_kinematics(m, m.frame_count - 1).positions[j];
}

// Grid position of a grab from its name: row (high/middle/low), column (right/center/left).
std::pair<int, int> grid_of(const std::string& name) {
  const int row = name.find("high") != std::string::npos     ? 0
                  : name.find("middle") != std::string::npos ? 1
                                                             : 2;
  const int col = name.find("right") != std::string::npos    ? 0
                  : name.find("center") != std::string::npos ? 1
                                                             : 2;
  return {row, col};
}

struct MidpointStats {
  double mean_error_cm = 0, max_error_cm = 0;
  double min_t = 1, max_t = 0;    // position of the result along the segment between the two ends
  double max_off_segment_cm = 0;  // distance from the segment's line
  int pairs = 0;
};

std::vector<std::pair<int, int>> grid_pairs(const Space& s) {
  std::vector<std::pair<int, int>> pairs;
  for (int a = 0; a < s.clip_count(); ++a)
    for (int b = a + 1; b < s.clip_count(); ++b) {
      const auto ga = grid_of(s.clips[a].name), gb = grid_of(s.clips[b].name);
      if (std::abs(ga.first - gb.first) + std::abs(ga.second - gb.second) == 1)
        pairs.push_back({a, b});
    }
  return pairs;
}

// Each sample with its nearest other sample in the space, each unordered pair once.
std::vector<std::pair<int, int>> nearest_pairs(const Space& s) {
  std::vector<std::pair<int, int>> pairs;
  std::vector<int> idx;
  std::vector<double> dist;
  for (int i = 0; i < s.sample_count(); ++i) {
    nearest_samples(s.coords, s.coords.row(i).transpose(), 2, idx, dist);
    const int j = idx[0] == i ? idx[1] : idx[0];
    const std::pair<int, int> p{std::min(i, j), std::max(i, j)};
    if (std::find(pairs.begin(), pairs.end(), p) == pairs.end()) pairs.push_back(p);
  }
  return pairs;
}

MidpointStats midpoint_errors(const Space& s, const std::vector<std::pair<int, int>>& pairs) {
  MidpointStats st;
  for (const auto& [a, b] : pairs) {
    const Eigen::VectorXd mid = 0.5 * (s.coords.row(a) + s.coords.row(b)).transpose();
    auto r = synthesize(s, mid);
    REQUIRE(r.ok());
    CHECK(motion_validity_problem(r->motion, s.body_root) == "");
    const Eigen::Vector3d ea = wrist_end(s.samples[a]), eb = wrist_end(s.samples[b]);
    const Eigen::Vector3d e = wrist_end(r->motion);
    const double err = (e - 0.5 * (ea + eb)).norm();
    const Eigen::Vector3d ab = eb - ea;
    const double t = (e - ea).dot(ab) / ab.squaredNorm();
    st.min_t = std::min(st.min_t, t);
    st.max_t = std::max(st.max_t, t);
    st.max_off_segment_cm = std::max(st.max_off_segment_cm, (e - (ea + t * ab)).norm());
    st.mean_error_cm += err;
    st.max_error_cm = std::max(st.max_error_cm, err);
    ++st.pairs;
  }
  st.mean_error_cm /= st.pairs;
  return st;
}

}  // namespace

TEST_CASE("midpoint synthesis on the demo grabs, with and without dense resampling") {
  const std::vector<SourceClip> clips = demo_grabs();
  REQUIRE(clips.size() == 9);
  SpaceParameters p;
  p.cycle = CycleMode::None;
  p.samples = 0;
  auto sparse = build_space(clips, p);
  REQUIRE_MESSAGE(sparse.ok(), sparse.error());
  p.samples = 1000;
  p.seed = 1;
  auto dense = build_space(clips, p);
  REQUIRE_MESSAGE(dense.ok(), dense.error());
  CHECK(dense->sample_count() - dense->placed_samples == 1000);

  auto describe = [](const char* what, const MidpointStats& st) {
    char line[300];
    std::snprintf(
        line, sizeof line,
        "%s: %d pairs, wrist end to the pair's midpoint mean %.3f cm, max %.3f cm; position along "
        "the segment t in [%.3f, %.3f]; off the segment's line at most %.3f cm",
        what, st.pairs, st.mean_error_cm, st.max_error_cm, st.min_t, st.max_t,
        st.max_off_segment_cm);
    MESSAGE(line);
  };

  // (1) The grid's neighbouring source clips.
  const MidpointStats sparse_grid = midpoint_errors(*sparse, grid_pairs(*sparse));
  const MidpointStats dense_grid = midpoint_errors(*dense, grid_pairs(*dense));
  describe("without resampling, grid-neighbour clip pairs", sparse_grid);
  describe("with resampling (1000 samples), grid-neighbour clip pairs", dense_grid);
  CHECK(sparse_grid.pairs == 12);
  CHECK(dense_grid.pairs == 12);
  CHECK(sparse_grid.min_t > 0.3);
  CHECK(sparse_grid.max_t < 0.7);
  CHECK(dense_grid.min_t > 0.3);
  CHECK(dense_grid.max_t < 0.7);
  double floor_cm = 0.0;  // the exact 50/50 blend of the two clips
  for (const auto& [a, b] : grid_pairs(*sparse)) {
    const Motion half =
        blend_motions({&sparse->samples[a], &sparse->samples[b]}, {0.5, 0.5}, sparse->body());
    floor_cm +=
        (wrist_end(half) - 0.5 * (wrist_end(sparse->samples[a]) + wrist_end(sparse->samples[b])))
            .norm() /
        12.0;
  }
  MESSAGE("the exact 50/50 blend of each grid-neighbour pair: mean " << floor_cm << " cm");
  CHECK(dense_grid.mean_error_cm < sparse_grid.mean_error_cm);  // paper Fig. 5
  CHECK(dense_grid.mean_error_cm < floor_cm + 0.5);

  // (2) Neighbouring samples of each space.
  const MidpointStats sparse_nn = midpoint_errors(*sparse, nearest_pairs(*sparse));
  const MidpointStats dense_nn = midpoint_errors(*dense, nearest_pairs(*dense));
  describe("without resampling, nearest-neighbour sample pairs", sparse_nn);
  describe("with resampling (1000 samples), nearest-neighbour sample pairs", dense_nn);
  CHECK(sparse_nn.pairs >= 5);
  CHECK(dense_nn.pairs >= 400);
  CHECK(dense_nn.min_t > 0.0);
  CHECK(dense_nn.max_t < 1.0);
  CHECK(sparse_nn.min_t > 0.0);
  CHECK(sparse_nn.max_t < 1.0);
  CHECK(dense_nn.mean_error_cm < 0.25 * sparse_nn.mean_error_cm);  // paper Fig. 5
}
