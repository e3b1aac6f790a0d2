#include "core/motion/rotation.h"

#include <cmath>

namespace manimo {

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

Eigen::Vector3d unit_axis(int a) { return Eigen::Vector3d::Unit(a); }

// The angle equivalent to `a` (mod 360) nearest to `ref`.
double nearest_turn(double a, double ref) { return a + 360.0 * std::round((ref - a) / 360.0); }
}  // namespace

Eigen::Quaterniond euler_to_quat(const std::array<int, 3>& axes,
                                 const std::array<double, 3>& degrees) {
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
  for (int i = 0; i < 3; ++i)
    q = q * Eigen::Quaterniond(Eigen::AngleAxisd(degrees[i] * kDeg, unit_axis(axes[i])));
  return q.normalized();
}

std::array<double, 3> quat_to_euler(const std::array<int, 3>& axes, const Eigen::Quaterniond& q,
                                    const std::array<double, 3>& previous) {
  const Eigen::Matrix3d r = q.normalized().toRotationMatrix();
  const Eigen::Vector3d e = r.eulerAngles(axes[0], axes[1], axes[2]) / kDeg;
  // For three distinct axes, (a, b, c) and (a + 180, 180 - b, c + 180) are the same rotation.
  const std::array<std::array<double, 3>, 2> candidates = {
      std::array<double, 3>{e[0], e[1], e[2]},
      std::array<double, 3>{e[0] + 180.0, 180.0 - e[1], e[2] + 180.0}};
  std::array<double, 3> best{};
  double best_cost = 1e300;
  for (const auto& c : candidates) {
    std::array<double, 3> s;
    double cost = 0;
    for (int i = 0; i < 3; ++i) {
      s[i] = nearest_turn(c[i], previous[i]);
      cost += std::abs(s[i] - previous[i]);
    }
    if (cost < best_cost) {
      best_cost = cost;
      best = s;
    }
  }
  // Near gimbal lock only the sum (or difference) of the outer angles is defined: keep the
  // first angle where it was and give the rest of the rotation to the last one.
  if (std::abs(std::cos(best[1] * kDeg)) < 1e-6) {
    std::array<double, 3> locked = {previous[0], best[1], 0.0};
    const Eigen::Quaterniond partial = euler_to_quat(axes, {locked[0], locked[1], 0.0});
    const Eigen::Quaterniond rest = partial.inverse() * q.normalized();
    const Eigen::AngleAxisd aa(rest);
    const double sign = aa.axis().dot(unit_axis(axes[2])) >= 0 ? 1.0 : -1.0;
    locked[2] = nearest_turn(sign * aa.angle() / kDeg, previous[2]);
    best = locked;
  }
  return best;
}

Eigen::Vector3d quat_log(const Eigen::Quaterniond& q_in) {
  Eigen::Quaterniond q = q_in.normalized();
  if (q.w() < 0) q.coeffs() = -q.coeffs();
  const Eigen::Vector3d v = q.vec();
  const double s = v.norm();
  if (s < 1e-12) return 2.0 * v;  // first-order: angle ~ 2 |v|
  return (2.0 * std::atan2(s, q.w()) / s) * v;
}

Eigen::Quaterniond quat_exp(const Eigen::Vector3d& v) {
  const double angle = v.norm();
  if (angle < 1e-12)
    return Eigen::Quaterniond(1.0, 0.5 * v.x(), 0.5 * v.y(), 0.5 * v.z()).normalized();
  return Eigen::Quaterniond(Eigen::AngleAxisd(angle, v / angle));
}

}  // namespace manimo
