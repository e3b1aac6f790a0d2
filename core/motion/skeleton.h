// A joint hierarchy as a BVH file declares it. Joints are stored parents-first (file
// order), so a single forward pass visits every parent before its children.
#pragma once
#include <Eigen/Core>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace manimo {

enum class Channel { Xposition, Yposition, Zposition, Xrotation, Yrotation, Zrotation };

bool channel_is_position(Channel c);
bool channel_is_rotation(Channel c);
int channel_axis(Channel c);  // 0 = X, 1 = Y, 2 = Z
const char* channel_name(Channel c);

struct Joint {
  std::string name;
  int parent = -1;                                   // index into Skeleton::joints; -1 for a root
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();  // rest offset from the parent, file units
  std::vector<Channel> channels;                     // 0, 3 or 6 channels in file order
  // A leaf joint may carry one End Site: a fixed point (e.g. a fingertip) with no channels.
  bool has_end_site = false;
  std::string end_site_name;  // "" when the file wrote a plain "End Site"
  Eigen::Vector3d end_site_offset = Eigen::Vector3d::Zero();

  bool has_position_channels() const;
  bool has_rotation_channels() const;
};

// Valid when joints[0] is a root, every parent index is smaller than its child's, and
// names are unique. Further joints with parent -1 are the roots of further hierarchies
// (motion_hierarchies.h); clips a space is built from have one.
struct Skeleton {
  std::vector<Joint> joints;

  int joint_count() const { return static_cast<int>(joints.size()); }
  int find(std::string_view name) const;  // -1 when absent
  int channel_count() const;              // total channels of one frame line
  int depth(int joint) const;             // 0 for the root
  std::vector<int> children(int joint) const;
};

// Motions hold their skeleton through this (see motion.h).
using SharedSkeleton = std::shared_ptr<const Skeleton>;
SharedSkeleton share_skeleton(Skeleton skeleton);
// One shared empty skeleton, the skeleton of a default-constructed motion.
const SharedSkeleton& empty_skeleton();

// "" when the two skeletons have the same joints, parents and channel layouts; otherwise a
// short description of the first difference (names the joint). Offsets are not compared.
std::string skeleton_difference(const Skeleton& a, const Skeleton& b);

}  // namespace manimo
