#include "core/motion/motion.h"

namespace manimo {

Motion make_rest_motion(const Skeleton& skeleton, int frames, double frame_time_s) {
  Motion m;
  m.skeleton = skeleton;
  m.frame_time_s = frame_time_s;
  m.frame_count = frames;
  const size_t n = static_cast<size_t>(frames) * skeleton.joint_count();
  m.rotations.assign(n, Eigen::Quaterniond::Identity());
  m.translations.resize(n);
  for (int f = 0; f < frames; ++f)
    for (int j = 0; j < skeleton.joint_count(); ++j)
      m.translation(f, j) = skeleton.joints[j].offset;
  return m;
}

}  // namespace manimo
