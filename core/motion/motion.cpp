#include "core/motion/motion.h"

namespace manimo {

Motion make_rest_motion(SharedSkeleton skeleton, int frames, double frame_time_s) {
  Motion m;
  m.set_skeleton(std::move(skeleton));
  const Skeleton& s = m.skeleton();
  m.frame_time_s = frame_time_s;
  m.frame_count = frames;
  const size_t n = static_cast<size_t>(frames) * s.joint_count();
  m.rotations.assign(n, Eigen::Quaterniond::Identity());
  m.translations.resize(n);
  for (int f = 0; f < frames; ++f)
    for (int j = 0; j < s.joint_count(); ++j) m.translation(f, j) = s.joints[j].offset;
  return m;
}

}  // namespace manimo
