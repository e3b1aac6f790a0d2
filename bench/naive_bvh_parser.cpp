#include "bench/naive_bvh_parser.h"

#include <array>
#include <sstream>

#include "core/motion/rotation.h"

namespace manimo::bench {
namespace {

bool channel_from(const std::string& s, Channel& c) {
  static const char* const names[] = {"Xposition", "Yposition", "Zposition",
                                      "Xrotation", "Yrotation", "Zrotation"};
  for (int i = 0; i < 6; ++i)
    if (s == names[i]) {
      c = Channel(i);
      return true;
    }
  return false;
}

}  // namespace

Result<Motion> parse_bvh_naive(const std::string& text) {
  std::istringstream in(text);
  Motion m;
  Skeleton sk;
  std::vector<int> stack;  // open blocks: joint indices, -2 for an End Site
  int opening = -1;        // what the next "{" opens
  std::string tok;
  in >> tok;
  if (tok != "HIERARCHY") return Error{"naive: expected HIERARCHY"};
  while (in >> tok && tok != "MOTION") {
    if (tok == "ROOT" || tok == "JOINT") {
      Joint j;
      in >> j.name;
      j.parent = stack.empty() ? -1 : stack.back();
      sk.joints.push_back(j);
      opening = sk.joint_count() - 1;
    } else if (tok == "End") {
      in >> tok;  // "Site"
      if (stack.empty() || stack.back() < 0) return Error{"naive: End Site outside a joint"};
      sk.joints[stack.back()].has_end_site = true;
      opening = -2;
    } else if (tok == "{") {
      stack.push_back(opening);
    } else if (tok == "}") {
      if (stack.empty()) return Error{"naive: unbalanced braces"};
      stack.pop_back();
    } else if (tok == "OFFSET") {
      if (stack.empty()) return Error{"naive: OFFSET outside a block"};
      Eigen::Vector3d o;
      in >> o.x() >> o.y() >> o.z();
      if (stack.back() == -2)
        sk.joints[stack[stack.size() - 2]].end_site_offset = o;
      else
        sk.joints[stack.back()].offset = o;
    } else if (tok == "CHANNELS") {
      if (stack.empty() || stack.back() < 0) return Error{"naive: CHANNELS outside a joint"};
      int n = 0;
      in >> n;
      for (int i = 0; i < n; ++i) {
        in >> tok;
        Channel c;
        if (!channel_from(tok, c)) return Error{"naive: unknown channel " + tok};
        sk.joints[stack.back()].channels.push_back(c);
      }
    } else {
      return Error{"naive: unexpected " + tok};
    }
  }
  if (!stack.empty()) return Error{"naive: unbalanced braces"};
  m.set_skeleton(std::move(sk));
  in >> tok >> m.frame_count;          // Frames: N
  in >> tok >> tok >> m.frame_time_s;  // Frame Time: t
  if (!in || m.frame_count < 0 || m.frame_time_s <= 0) return Error{"naive: bad MOTION header"};
  const int joints = m.skeleton().joint_count();
  m.rotations.resize(size_t(m.frame_count) * joints);
  m.translations.resize(size_t(m.frame_count) * joints);
  for (int f = 0; f < m.frame_count; ++f)
    for (int j = 0; j < joints; ++j) {
      const Joint& joint = m.skeleton().joints[j];
      Eigen::Vector3d t = joint.offset;
      std::array<int, 3> axes{};
      std::array<double, 3> degrees{};
      int rotations = 0;
      for (Channel c : joint.channels) {
        double v;
        if (!(in >> v)) return Error{"naive: frame " + std::to_string(f) + " is short"};
        if (channel_is_position(c))
          t[channel_axis(c)] = v;
        else if (rotations < 3) {
          axes[rotations] = channel_axis(c);
          degrees[rotations++] = v;
        }
      }
      m.translation(f, j) = t;
      m.rotation(f, j) =
          rotations == 3 ? euler_to_quat(axes, degrees) : Eigen::Quaterniond::Identity();
    }
  return m;
}

}  // namespace manimo::bench
