// A clip as another tool would store it: the whole motion rotated by `rotation` (an axis
// change) and scaled (a unit change), offsets and End Sites included.
#pragma once
#include <Eigen/Geometry>

#include "core/motion/motion.h"

namespace manimo::test {

inline Motion restyled(Motion m, const Eigen::Matrix3d& rotation, double scale) {
  const Eigen::Quaterniond q(rotation);
  Skeleton skeleton = m.skeleton();
  for (Joint& j : skeleton.joints) {
    j.offset = scale * rotation * j.offset;
    j.end_site_offset = scale * rotation * j.end_site_offset;
  }
  m.set_skeleton(std::move(skeleton));
  for (auto& t : m.translations) t = scale * rotation * t;
  for (auto& r : m.rotations) r = (q * r * q.conjugate()).normalized();
  return m;
}

}  // namespace manimo::test
