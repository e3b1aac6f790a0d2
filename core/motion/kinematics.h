// Forward kinematics: world positions and orientations of all joints (and End Sites).
#pragma once
#include <Eigen/Geometry>
#include <vector>

#include "core/motion/motion.h"

namespace manimo {

// One frame's world-space pose. end_sites[j] is meaningful only where joint j has an End Site.
struct WorldPose {
  std::vector<Eigen::Vector3d> positions;
  std::vector<Eigen::Quaterniond> orientations;
  std::vector<Eigen::Vector3d> end_sites;
};

// Fills `pose` (resized as needed, so a caller can reuse it across frames).
void forward_kinematics(const Motion& motion, int frame, WorldPose& pose);
WorldPose forward_kinematics(const Motion& motion, int frame);

// World positions of every joint for every frame: [frame * joint_count + joint].
std::vector<Eigen::Vector3d> joint_positions_all_frames(const Motion& motion);

}  // namespace manimo
