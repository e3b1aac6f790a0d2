#include "core/motion/two_bone_ik.h"

#include <algorithm>
#include <cmath>

#include "core/motion/reach_frames.h"

namespace manimo {

Eigen::Quaterniond segment_frame(const Eigen::Vector3d& bone_dir, const Eigen::Vector3d& hinge) {
  Eigen::Matrix3d m;
  const Eigen::Vector3d y = -bone_dir;
  m.col(0) = hinge;
  m.col(1) = y;
  m.col(2) = hinge.cross(y);
  return Eigen::Quaterniond(m).normalized();
}

// A unit vector perpendicular to `dir`, as close to `hint` as possible.
static Eigen::Vector3d perpendicular_toward(const Eigen::Vector3d& dir,
                                            const Eigen::Vector3d& hint) {
  Eigen::Vector3d p = hint - hint.dot(dir) * dir;
  if (p.norm() < 1e-9) {
    // The pole is along the chain: any perpendicular will do; pick one deterministically.
    const Eigen::Vector3d other =
        std::abs(dir.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
    p = other - other.dot(dir) * dir;
  }
  return p.normalized();
}

TwoBoneIkSolution solve_two_bone_ik(const Eigen::Vector3d& root, double upper_cm, double lower_cm,
                                    const Eigen::Vector3d& target, const Eigen::Vector3d& pole,
                                    double hinge_sign) {
  TwoBoneIkSolution s;
  Eigen::Vector3d to_target = target - root;
  double d = to_target.norm();
  const Eigen::Vector3d dir =
      d > 1e-9 ? Eigen::Vector3d(to_target / d) : Eigen::Vector3d(-Eigen::Vector3d::UnitY());
  const double max_reach = upper_cm + lower_cm;
  const double min_reach = std::abs(upper_cm - lower_cm);
  s.reached = d <= max_reach && d >= min_reach;
  d = std::clamp(d, min_reach + 1e-9, max_reach);
  // Law of cosines: the angle at the root between the chain's line and the upper bone.
  const double cos_root = std::clamp(
      (upper_cm * upper_cm + d * d - lower_cm * lower_cm) / (2 * upper_cm * d), -1.0, 1.0);
  const double sin_root = std::sqrt(std::max(0.0, 1 - cos_root * cos_root));
  const Eigen::Vector3d bend = perpendicular_toward(dir, pole);
  s.mid = root + upper_cm * (cos_root * dir + sin_root * bend);
  s.end = root + d * dir;
  // Both bones lie in the plane spanned by dir and bend; the hinge is its normal.
  const Eigen::Vector3d hinge = (hinge_sign * bend.cross(dir)).normalized();
  s.upper_world = segment_frame((s.mid - root).normalized(), hinge);
  s.lower_world = segment_frame((s.end - s.mid).normalized(), hinge);
  return s;
}

bool reach_keeping_bend(const Eigen::Vector3d& S, const Eigen::Vector3d& E,
                        const Eigen::Vector3d& W, const Eigen::Quaterniond& above_world,
                        const Eigen::Quaterniond& root_world, const Eigen::Vector3d& goal,
                        Eigen::Quaterniond& root_local, Eigen::Quaterniond& mid_local) {
  using One = Eigen::Array<double, 1, 1>;
  const auto vec = [](const Eigen::Vector3d& v) {
    return Vec3s<One>{One(v.x()), One(v.y()), One(v.z())};
  };
  const auto quat = [](const Eigen::Quaterniond& q) {
    return Quats<One>{One(q.w()), One(q.x()), One(q.y()), One(q.z())};
  };
  Quats<One> root = quat(root_local), mid = quat(mid_local);
  Eigen::Array<bool, 1, 1> reached;
  reach_keeping_bend_frames(vec(S), vec(E), vec(W), quat(above_world), quat(root_world), vec(goal),
                            root, mid, &reached);
  root_local = Eigen::Quaterniond(root.w(0), root.x(0), root.y(0), root.z(0));
  mid_local = Eigen::Quaterniond(mid.w(0), mid.x(0), mid.y(0), mid.z(0));
  return reached(0);
}

}  // namespace manimo
