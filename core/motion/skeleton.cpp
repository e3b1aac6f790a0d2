#include "core/motion/skeleton.h"

namespace manimo {

SharedSkeleton share_skeleton(Skeleton skeleton) {
  return std::make_shared<const Skeleton>(std::move(skeleton));
}

const SharedSkeleton& empty_skeleton() {
  static const SharedSkeleton empty = share_skeleton(Skeleton{});
  return empty;
}

bool channel_is_position(Channel c) {
  return c == Channel::Xposition || c == Channel::Yposition || c == Channel::Zposition;
}
bool channel_is_rotation(Channel c) { return !channel_is_position(c); }

int channel_axis(Channel c) {
  switch (c) {
    case Channel::Xposition:
    case Channel::Xrotation:
      return 0;
    case Channel::Yposition:
    case Channel::Yrotation:
      return 1;
    default:
      return 2;
  }
}

const char* channel_name(Channel c) {
  switch (c) {
    case Channel::Xposition:
      return "Xposition";
    case Channel::Yposition:
      return "Yposition";
    case Channel::Zposition:
      return "Zposition";
    case Channel::Xrotation:
      return "Xrotation";
    case Channel::Yrotation:
      return "Yrotation";
    case Channel::Zrotation:
      return "Zrotation";
  }
  return "?";
}

bool Joint::has_position_channels() const {
  for (Channel c : channels)
    if (channel_is_position(c)) return true;
  return false;
}

bool Joint::has_rotation_channels() const {
  for (Channel c : channels)
    if (channel_is_rotation(c)) return true;
  return false;
}

int Skeleton::find(std::string_view name) const {
  for (int i = 0; i < joint_count(); ++i)
    if (joints[i].name == name) return i;
  return -1;
}

int Skeleton::channel_count() const {
  int n = 0;
  for (const Joint& j : joints) n += static_cast<int>(j.channels.size());
  return n;
}

int Skeleton::depth(int joint) const {
  int d = 0;
  for (int p = joints[joint].parent; p >= 0; p = joints[p].parent) ++d;
  return d;
}

std::vector<int> Skeleton::children(int joint) const {
  std::vector<int> out;
  for (int i = 0; i < joint_count(); ++i)
    if (joints[i].parent == joint) out.push_back(i);
  return out;
}

std::string skeleton_difference(const Skeleton& a, const Skeleton& b) {
  const int n = std::min(a.joint_count(), b.joint_count());
  for (int i = 0; i < n; ++i) {
    const Joint& ja = a.joints[i];
    const Joint& jb = b.joints[i];
    if (ja.name != jb.name)
      return "joint " + std::to_string(i) + " is '" + ja.name + "' in one and '" + jb.name +
             "' in the other";
    if (ja.parent != jb.parent) return "joint '" + ja.name + "' has different parents";
    if (ja.channels != jb.channels) return "joint '" + ja.name + "' has different channels";
  }
  if (a.joint_count() != b.joint_count())
    return "joint counts differ (" + std::to_string(a.joint_count()) + " vs " +
           std::to_string(b.joint_count()) + "); first extra joint '" +
           (a.joint_count() > n ? a.joints[n].name : b.joints[n].name) + "'";
  return "";
}

}  // namespace manimo
