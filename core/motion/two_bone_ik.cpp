#include "core/motion/two_bone_ik.h"

#include <algorithm>
#include <cmath>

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
  const Eigen::Vector3d u = S - E, v = W - E, to_goal = goal - S;
  const double upper = u.norm(), lower = v.norm();
  const double max_reach = upper + lower, min_reach = std::abs(upper - lower);
  double d = to_goal.norm();
  const bool reached = d <= max_reach && d >= min_reach;
  d = std::clamp(d, min_reach + 1e-9, max_reach);
  // Elbow: the angle between its bones that puts the end at distance d from the root (law
  // of cosines), reached by turning about its own hinge. Sines and cosines throughout, no
  // inverse trigonometry: this runs once per frame of every synthesis in a space that keeps
  // an effector (core/space/effector_blend.h).
  const double cos_new =
      std::clamp((upper * upper + lower * lower - d * d) / (2 * upper * lower), -1.0, 1.0);
  const double sin_new = std::sqrt(1.0 - cos_new * cos_new);
  Eigen::Vector3d axis = u.cross(v);
  const double cos_old = u.dot(v) / (upper * lower), sin_old = axis.norm() / (upper * lower);
  if (axis.norm() < 1e-9) axis = u.cross(to_goal);  // a straight chain bends toward the goal
  Eigen::Quaterniond r_mid_local = Eigen::Quaterniond::Identity();  // in the root's frame
  Eigen::Vector3d bent = W - S;
  if (axis.norm() > 1e-12) {
    // The turn new - old as (cos, sin), then its half angle.
    const double cos_turn = cos_new * cos_old + sin_new * sin_old;
    const double sin_turn = sin_new * cos_old - cos_new * sin_old;
    double c_half = std::sqrt(std::max(0.0, 0.5 * (1.0 + cos_turn)));
    double s_half = c_half > 1e-6 ? sin_turn / (2.0 * c_half)
                                  : std::copysign(std::sqrt(0.5 * (1.0 - cos_turn)), sin_turn);
    const double norm = std::hypot(c_half, s_half);  // rounding: keep it a unit quaternion
    c_half /= norm, s_half /= norm;
    const Eigen::Vector3d n = axis.normalized();
    const Eigen::Quaterniond r_mid(c_half, s_half * n.x(), s_half * n.y(), s_half * n.z());
    bent = E + r_mid * v - S;
    const Eigen::Vector3d n_local = root_world.conjugate() * n;
    r_mid_local = Eigen::Quaterniond(c_half, s_half * n_local.x(), s_half * n_local.y(),
                                     s_half * n_local.z());
  }
  // Root: the smallest rotation taking the bent chain's end direction onto the goal's
  // (none when the two are opposite: the chain is never turned around), in its parent's
  // frame: half the angle as (|a||b| + a.b, a x b), normalised.
  Eigen::Quaterniond r_root_local = Eigen::Quaterniond::Identity();
  const Eigen::Vector3d cross = bent.cross(to_goal);
  const double scale = bent.norm() * to_goal.norm();
  if (cross.norm() >= 1e-12 * std::max(1.0, scale)) {
    const Eigen::Vector3d c_local = above_world.conjugate() * cross;
    r_root_local =
        Eigen::Quaterniond(scale + bent.dot(to_goal), c_local.x(), c_local.y(), c_local.z());
    r_root_local.normalize();
  }
  // World turns as local ones: the root turns in its parent's frame, the middle joint in the
  // root's (before the root's own turn, which carries it along).
  const Eigen::Quaterniond new_root = (r_root_local * root_local).normalized();
  const Eigen::Quaterniond new_mid = (r_mid_local * mid_local).normalized();
  // Keep each quaternion's sign continuous with the one it replaces.
  root_local = new_root.dot(root_local) < 0 ? Eigen::Quaterniond(-new_root.coeffs()) : new_root;
  mid_local = new_mid.dot(mid_local) < 0 ? Eigen::Quaterniond(-new_mid.coeffs()) : new_mid;
  return reached;
}

}  // namespace manimo
