#include "app/bench_scene.h"

#include <cmath>

#include "core/bvh/bvh.h"
#include "core/motion/kinematics.h"
#include "core/motion/root_motion.h"

namespace manimo::app {

Result<BenchScene> load_bench_scene(const std::string& bvh_path) {
  Result<BvhReadResult> read = read_bvh(bvh_path);
  if (!read) return Error{read.error()};
  BenchScene scene;
  scene.motion = std::move(read->motion);
  scene.floating = translating_joints(scene.motion);
  if (scene.motion.frame_count < 2)
    return Error{bvh_path + ": the benchmark needs a clip of at least 2 frames"};
  return scene;
}

void bench_scene_fill(BenchScene& scene, double dt_s, render::ViewRequest& view) {
  scene.time_s += dt_s;
  const Motion& m = scene.motion;
  const int n = m.frame_count;
  const int frame = int(std::fmod(scene.time_s / m.frame_time_s, double(n)));
  WorldPose pose;
  forward_kinematics(m, frame, pose);
  view.skeletons.push_back(render::make_skeleton_pose(m.skeleton(), pose, render::kSynthesisedColor,
                                                      false, scene.floating));
  forward_kinematics(m, (frame + n / 2) % n, pose);
  render::SkeletonPose beside =
      render::make_skeleton_pose(m.skeleton(), pose, render::kPreviewColor, false, scene.floating);
  for (Eigen::Vector3d& p : beside.joint_positions) p.x() -= 80;
  for (Eigen::Vector3d& p : beside.end_sites) p.x() -= 80;
  view.skeletons.push_back(std::move(beside));

  const int wrist = m.skeleton().find("RightHand");
  render::Trail root{{}, {0.93f, 0.55f, 0.20f, 1.0f}}, hand{{}, {1.0f, 0.85f, 0.3f, 1.0f}};
  for (int f = 0; f <= frame; ++f) {
    forward_kinematics(m, f, pose);
    root.points.push_back({pose.positions[0].x(), 0.5, pose.positions[0].z()});
    if (wrist >= 0) hand.points.push_back(pose.positions[wrist]);
  }
  view.trails.push_back(std::move(root));
  if (wrist >= 0) view.trails.push_back(std::move(hand));
}

}  // namespace manimo::app
