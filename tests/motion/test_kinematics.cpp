#include <doctest/doctest.h>

#include <cmath>

#include "core/motion/kinematics.h"
#include "core/motion/rotation.h"

using namespace manimo;

namespace {
Skeleton chain3() {
  // root -> a (offset 0,10,0) -> b (offset 5,0,0), b has an End Site at (0,0,2).
  Skeleton s;
  s.joints.push_back({"root", -1, {0, 0, 0}, {}, false, "", {0, 0, 0}});
  s.joints.push_back({"a", 0, {0, 10, 0}, {}, false, "", {0, 0, 0}});
  s.joints.push_back({"b", 1, {5, 0, 0}, {}, true, "", {0, 0, 2}});
  return s;
}
}  // namespace

TEST_CASE("euler_to_quat follows file order: ZXY means Rz * Rx * Ry") {
  const Eigen::Quaterniond q = euler_to_quat({2, 0, 1}, {90, 0, 0});
  const Eigen::Vector3d x = q * Eigen::Vector3d::UnitX();
  CHECK(x.x() == doctest::Approx(0).epsilon(1e-12));
  CHECK(x.y() == doctest::Approx(1));
  // Rz(90) * Rx(90): X rotation applied first to the vector, then Z.
  const Eigen::Quaterniond q2 = euler_to_quat({2, 0, 1}, {90, 90, 0});
  const Eigen::Vector3d y = q2 * Eigen::Vector3d::UnitY();  // Rx(90) y = z; Rz(90) z = z
  CHECK(y.z() == doctest::Approx(1));
}

TEST_CASE("quat_to_euler round-trips and stays continuous with the previous frame") {
  const std::array<std::array<int, 3>, 3> orders = {{{2, 0, 1}, {0, 1, 2}, {2, 1, 0}}};
  for (const auto& axes : orders) {
    for (double a : {-170.0, -45.0, 10.0, 179.0})
      for (double b : {-80.0, 0.0, 35.0})
        for (double c : {-120.0, 5.0, 178.0}) {
          const Eigen::Quaterniond q = euler_to_quat(axes, {a, b, c});
          const auto e = quat_to_euler(axes, q, {a + 3, b - 2, c + 1});
          CHECK(e[0] == doctest::Approx(a).epsilon(1e-9));
          CHECK(e[1] == doctest::Approx(b).epsilon(1e-9));
          CHECK(e[2] == doctest::Approx(c).epsilon(1e-9));
        }
  }
  // Crossing +-180: the result follows the previous angle past 180 instead of jumping.
  const Eigen::Quaterniond q = euler_to_quat({2, 0, 1}, {0, 0, -179});
  const auto e = quat_to_euler({2, 0, 1}, q, {0, 0, 179.5});
  CHECK(e[2] == doctest::Approx(181.0));
}

TEST_CASE("quat_log and quat_exp are inverse") {
  const Eigen::Quaterniond q = euler_to_quat({0, 1, 2}, {30, -60, 100});
  const Eigen::Quaterniond back = quat_exp(quat_log(q));
  CHECK(std::abs(std::abs(back.dot(q)) - 1.0) < 1e-12);
  CHECK(quat_log(Eigen::Quaterniond::Identity()).norm() == 0.0);
}

TEST_CASE("forward kinematics matches positions computed by hand") {
  Motion m = make_rest_motion(chain3(), 2, 1.0 / 30);
  m.translation(1, 0) = {1, 2, 3};
  m.rotation(1, 0) = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY());  // x -> -z
  m.rotation(1, 1) = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ());  // x -> y
  const WorldPose rest = forward_kinematics(m, 0);
  CHECK((rest.positions[2] - Eigen::Vector3d(5, 10, 0)).norm() < 1e-12);
  CHECK((rest.end_sites[2] - Eigen::Vector3d(5, 10, 2)).norm() < 1e-12);
  const WorldPose p = forward_kinematics(m, 1);
  // a = root + Ry(90) (0,10,0) = (1,12,3); b = a + Ry(90) Rz(90) (5,0,0) = a + Ry(90) (0,5,0).
  CHECK((p.positions[1] - Eigen::Vector3d(1, 12, 3)).norm() < 1e-12);
  CHECK((p.positions[2] - Eigen::Vector3d(1, 17, 3)).norm() < 1e-12);
  // End Site (0,0,2) under Ry(90)Rz(90): Rz keeps z, Ry(90) maps z to x.
  CHECK((p.end_sites[2] - Eigen::Vector3d(3, 17, 3)).norm() < 1e-12);
}
