#include "core/motion/kinematics.h"

namespace manimo {

void forward_kinematics(const Motion& motion, int frame, WorldPose& pose) {
  const int n = motion.joint_count();
  pose.positions.resize(n);
  pose.orientations.resize(n);
  pose.end_sites.resize(n);
  for (int j = 0; j < n; ++j) {
    const Joint& joint = motion.skeleton().joints[j];
    const Eigen::Quaterniond& local_r = motion.rotation(frame, j);
    const Eigen::Vector3d& local_t = motion.translation(frame, j);
    if (joint.parent < 0) {
      pose.orientations[j] = local_r;
      pose.positions[j] = local_t;
    } else {
      const Eigen::Quaterniond& pr = pose.orientations[joint.parent];
      pose.orientations[j] = pr * local_r;
      pose.positions[j] = pose.positions[joint.parent] + pr * local_t;
    }
    pose.end_sites[j] =
        joint.has_end_site
            ? Eigen::Vector3d(pose.positions[j] + pose.orientations[j] * joint.end_site_offset)
            : pose.positions[j];
  }
}

WorldPose forward_kinematics(const Motion& motion, int frame) {
  WorldPose pose;
  forward_kinematics(motion, frame, pose);
  return pose;
}

std::vector<Eigen::Vector3d> joint_positions_all_frames(const Motion& motion) {
  std::vector<Eigen::Vector3d> out;
  out.reserve(static_cast<size_t>(motion.frame_count) * motion.joint_count());
  WorldPose pose;
  for (int f = 0; f < motion.frame_count; ++f) {
    forward_kinematics(motion, f, pose);
    out.insert(out.end(), pose.positions.begin(), pose.positions.end());
  }
  return out;
}

}  // namespace manimo
