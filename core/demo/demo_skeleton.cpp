#include "core/demo/demo_skeleton.h"

namespace manimo {

namespace {
const std::vector<Channel> kRootChannels = {Channel::Xposition, Channel::Yposition,
                                            Channel::Zposition, Channel::Zrotation,
                                            Channel::Xrotation, Channel::Yrotation};
const std::vector<Channel> kJointChannels = {Channel::Zrotation, Channel::Xrotation,
                                             Channel::Yrotation};

Joint joint(const char* name, int parent, Eigen::Vector3d offset) {
  Joint j;
  j.name = name;
  j.parent = parent;
  j.offset = offset;
  j.channels = parent < 0 ? kRootChannels : kJointChannels;
  return j;
}

Joint with_end_site(Joint j, Eigen::Vector3d end) {
  j.has_end_site = true;
  j.end_site_offset = end;
  return j;
}
}  // namespace

Skeleton demo_skeleton() {
  namespace dj = demo_joint;
  using V = Eigen::Vector3d;
  const DemoBody b;
  Skeleton s;
  auto& j = s.joints;
  j.push_back(joint("Hips", -1, V(0, b.hips_height_cm, 0)));
  j.push_back(joint("Spine", dj::hips, V(0, 10, 0)));
  j.push_back(joint("Chest", dj::spine, V(0, 15, 0)));
  j.push_back(joint("Neck", dj::chest, V(0, 25, 0)));
  j.push_back(with_end_site(joint("Head", dj::neck, V(0, 10, 0)), V(0, 20, 0)));
  // Shoulders hang off the chest (no clavicle joint in the paper's skeleton).
  j.push_back(joint("LeftUpperArm", dj::chest, V(18, 22, 0)));
  j.push_back(joint("LeftForearm", dj::left_upper_arm, V(0, -b.upper_arm_cm, 0)));
  j.push_back(
      with_end_site(joint("LeftHand", dj::left_forearm, V(0, -b.forearm_cm, 0)), V(0, -18, 0)));
  j.push_back(joint("RightUpperArm", dj::chest, V(-18, 22, 0)));
  j.push_back(joint("RightForearm", dj::right_upper_arm, V(0, -b.upper_arm_cm, 0)));
  j.push_back(
      with_end_site(joint("RightHand", dj::right_forearm, V(0, -b.forearm_cm, 0)), V(0, -18, 0)));
  j.push_back(joint("LeftThigh", dj::hips, V(9, -5, 0)));
  j.push_back(joint("LeftShin", dj::left_thigh, V(0, -b.thigh_cm, 0)));
  j.push_back(with_end_site(joint("LeftFoot", dj::left_shin, V(0, -b.shin_cm, 0)),
                            V(0, -b.ankle_height_cm, 15)));
  j.push_back(joint("RightThigh", dj::hips, V(-9, -5, 0)));
  j.push_back(joint("RightShin", dj::right_thigh, V(0, -b.thigh_cm, 0)));
  j.push_back(with_end_site(joint("RightFoot", dj::right_shin, V(0, -b.shin_cm, 0)),
                            V(0, -b.ankle_height_cm, 15)));
  return s;
}

}  // namespace manimo
