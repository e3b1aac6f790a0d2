// Which joint is the moving body root, which is the right wrist: found from the data or by name.
#include <doctest/doctest.h>

#include "core/motion/body_joints.h"

using namespace manimo;

TEST_CASE("joint helpers: the moving root under a static joint, the right wrist by name") {
  Skeleton s;
  using C = Channel;
  s.joints.push_back(
      {"joint_Root", -1, {0, 0, 0}, {C::Xposition, C::Yposition, C::Zposition}, false, "", {}});
  s.joints.push_back(
      {"Hips", 0, {0, 90, 0}, {C::Xposition, C::Yposition, C::Zposition}, false, "", {}});
  s.joints.push_back({"LeftHand", 1, {10, 0, 0}, {}, false, "", {}});
  s.joints.push_back({"RightHand", 1, {-10, 0, 0}, {}, false, "", {}});
  Motion m = make_rest_motion(s, 3, 1.0 / 30);
  for (int f = 0; f < 3; ++f) m.translation(f, 1) = Eigen::Vector3d(0, 90, f);
  CHECK(moving_root_joint(m) == 1);
  CHECK(right_wrist_joint(s) == 3);
  Skeleton none;
  none.joints.push_back({"root", -1, {0, 0, 0}, {}, false, "", {}});
  CHECK(right_wrist_joint(none) == -1);
  // Suffix conventions: the Bandai clips' Hand_R (not Hand_L, not LowerArm_R), Blender's hand.R.
  for (const char* right : {"Hand_R", "hand.R", "Hand-R"}) {
    Skeleton b;
    b.joints.push_back({"Chest", -1, {0, 0, 0}, {}, false, "", {}});
    b.joints.push_back({"LowerArm_R", 0, {-10, 0, 0}, {}, false, "", {}});
    b.joints.push_back({"Hand_L", 0, {10, 0, 0}, {}, false, "", {}});
    b.joints.push_back({right, 1, {-10, 0, 0}, {}, false, "", {}});
    CHECK_MESSAGE(right_wrist_joint(b) == 3, right);
  }
}
