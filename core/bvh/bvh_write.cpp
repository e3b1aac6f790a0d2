// BVH writer: the hierarchy exactly as read (names, offsets, End Sites, channel order) and
// the motion as Euler angles chosen continuous with the previous frame's.
#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>

#include "core/base/atomic_file.h"
#include "core/base/number_text.h"
#include "core/bvh/bvh.h"
#include "core/bvh/bvh_lexer.h"
#include "core/motion/frame_time.h"
#include "core/motion/rotation.h"

namespace manimo {

namespace {

// Angles and positions: the shortest of 6, 9, 12 or 15 significant digits that stays within
// 1e-12 (relative, absolute below 1) of the value (15 digits always do). That keeps
// every value far below any FK tolerance while 0.618737 read from a file and passed through
// a quaternion is written back as 0.618737, not 0.618737000000001, and 4.7e-23 as 0.
void append_number(std::string& out, double v) {
  char buf[64];
  if (std::abs(v) <= 1e-12) v = 0;  // rounding noise such as 4.7e-23, and the sign of -0
  const double tolerance = 1e-12 * std::max(1.0, std::abs(v));
  for (int digits : {6, 9, 12, 15}) {
    const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, digits);
    double back = 0;
    std::from_chars(buf, r.ptr, back);
    if (std::abs(back - v) <= tolerance) {
      out.append(buf, r.ptr);
      return;
    }
  }
  const auto r = std::to_chars(buf, buf + sizeof buf, v);  // not reached: exact text
  out.append(buf, r.ptr);
}

// The frame time must survive exactly (1/30 is not 0.033333), so it gets the shortest text
// that reads back to the same double.
void append_exact(std::string& out, double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, r.ptr);
}

void append_indent(std::string& out, int depth) { out.append(static_cast<size_t>(depth), '\t'); }

void append_offset(std::string& out, int depth, const Eigen::Vector3d& o) {
  append_indent(out, depth);
  out += "OFFSET ";
  for (int i = 0; i < 3; ++i) {
    if (i) out += ' ';
    append_number(out, o[i]);
  }
  out += '\n';
}

void append_hierarchy(std::string& out, const Skeleton& sk) {
  out += "HIERARCHY\n";
  // Joints are stored in file order (depth-first), so closing braces follow from depths.
  std::vector<int> open;  // joints whose '}' is still to be written
  auto close_until = [&](int depth) {
    while (static_cast<int>(open.size()) > depth) {
      const int j = open.back();
      const int d = static_cast<int>(open.size());
      const Joint& joint = sk.joints[j];
      if (joint.has_end_site) {
        append_indent(out, d);
        out += joint.end_site_name.empty() ? "End Site" : "End Site " + joint.end_site_name;
        out += '\n';
        append_indent(out, d);
        out += "{\n";
        append_offset(out, d + 1, joint.end_site_offset);
        append_indent(out, d);
        out += "}\n";
      }
      append_indent(out, d - 1);
      out += "}\n";
      open.pop_back();
    }
  };
  std::vector<int> depths(sk.joints.size(), 0);  // Skeleton::depth walks up: quadratic here
  for (int j = 0; j < sk.joint_count(); ++j) {
    const Joint& joint = sk.joints[j];
    const int depth = joint.parent < 0 ? 0 : depths[joint.parent] + 1;
    depths[j] = depth;
    close_until(depth);
    append_indent(out, depth);
    out += joint.parent < 0 ? "ROOT " : "JOINT ";
    out += joint.name;
    out += '\n';
    append_indent(out, depth);
    out += "{\n";
    append_offset(out, depth + 1, joint.offset);
    append_indent(out, depth + 1);
    out += "CHANNELS ";
    out += std::to_string(joint.channels.size());
    for (Channel c : joint.channels) {
      out += ' ';
      out += channel_name(c);
    }
    out += '\n';
    open.push_back(j);
  }
  close_until(0);
}

}  // namespace

std::string format_bvh(const Motion& motion) {
  const Skeleton& sk = motion.skeleton();
  std::string out;
  out.reserve(4096 + static_cast<size_t>(motion.frame_count) * sk.channel_count() * 12);
  append_hierarchy(out, sk);
  out += "MOTION\nFrames: ";
  out += std::to_string(motion.frame_count);
  out += "\nFrame Time: ";
  append_exact(out, motion.frame_time_s);
  out += '\n';

  // Per joint: rotation axes in file order and the previous frame's angles (0 at the start).
  const int n = sk.joint_count();
  std::vector<std::array<int, 3>> axes(n);
  std::vector<std::array<double, 3>> previous(n, std::array<double, 3>{0, 0, 0});
  for (int j = 0; j < n; ++j) {
    int k = 0;
    for (Channel c : sk.joints[j].channels)
      if (channel_is_rotation(c) && k < 3) axes[j][k++] = channel_axis(c);
  }
  for (int f = 0; f < motion.frame_count; ++f) {
    bool first = true;
    for (int j = 0; j < n; ++j) {
      const Joint& joint = sk.joints[j];
      if (joint.channels.empty()) continue;
      std::array<double, 3> euler{0, 0, 0};
      if (joint.has_rotation_channels()) {
        euler = quat_to_euler(axes[j], motion.rotation(f, j), previous[j]);
        previous[j] = euler;
      }
      const Eigen::Vector3d& t = motion.translation(f, j);
      int k = 0;
      for (Channel c : joint.channels) {
        if (!first) out += ' ';
        first = false;
        append_number(out, channel_is_position(c) ? t[channel_axis(c)] : euler[k++]);
      }
    }
    out += '\n';
  }
  return out;
}

Status validate_bvh_motion(const Motion& m) {
  const Skeleton& sk = m.skeleton();
  const int n = sk.joint_count();
  if (n == 0) return Error{"the skeleton has no joints"};
  for (int j = 0; j < n; ++j) {
    const Joint& joint = sk.joints[j];
    // Further roots (parent -1) start further hierarchies, as in the file.
    if (j == 0 ? joint.parent != -1 : joint.parent >= j || joint.parent < -1)
      return Error{"joint '" + joint.name + "' does not come after its parent"};
    // The reader takes a name as the trimmed rest of its line, up to a '{'.
    const auto readable = [](const std::string& name) {
      return name.find_first_of("\r\n{") == std::string::npos &&
             (name.empty() || (name.front() != ' ' && name.front() != '\t' && name.back() != ' ' &&
                               name.back() != '\t'));
    };
    if (joint.name.empty() || !readable(joint.name))
      return Error{"joint " + std::to_string(j) +
                   " has a name that cannot be written: " + quoted(joint.name)};
    if (joint.has_end_site && !readable(joint.end_site_name))
      return Error{"the End Site of joint '" + joint.name + "' has a name that cannot be written"};
    if (!joint.offset.allFinite() || !joint.end_site_offset.allFinite())
      return Error{"joint '" + joint.name + "' has a non-finite OFFSET"};
    int rot = 0, pos = 0;
    for (Channel c : joint.channels) (channel_is_rotation(c) ? rot : pos)++;
    if ((rot != 0 && rot != 3) || (pos != 0 && pos != 3))
      return Error{"joint '" + joint.name + "' has a channel layout BVH cannot hold"};
  }
  if (!(m.frame_time_s > 0) || !std::isfinite(m.frame_time_s))
    return Error{"the frame time is not a positive number of seconds"};
  if (m.frame_time_s < kMinFrameTimeS || m.frame_time_s > kMaxFrameTimeS)
    return Error{"the frame time " + number_text(m.frame_time_s) + " s is out of range (" +
                 number_text(kMinFrameTimeS) + " to " + number_text(kMaxFrameTimeS) + " seconds)"};
  const size_t expected = static_cast<size_t>(m.frame_count) * n;
  if (m.frame_count < 0 || m.rotations.size() != expected || m.translations.size() != expected)
    return Error{"the motion's arrays do not match its frame and joint counts"};
  for (int f = 0; f < m.frame_count; ++f)
    for (int j = 0; j < n; ++j) {
      const Joint& joint = sk.joints[j];
      const Eigen::Quaterniond& q = m.rotation(f, j);
      const Eigen::Vector3d& t = m.translation(f, j);
      const std::string where = " of joint '" + joint.name + "' in frame " + std::to_string(f + 1);
      if (!q.coeffs().allFinite() || std::abs(q.norm() - 1.0) > 1e-6)
        return Error{"the rotation" + where + " is not a unit quaternion"};
      if (!t.allFinite()) return Error{"the translation" + where + " is not finite"};
      if (!joint.has_rotation_channels() &&
          q.angularDistance(Eigen::Quaterniond::Identity()) > 1e-6)
        return Error{"the rotation" + where +
                     " cannot be written: the joint has no rotation channels"};
      if (!joint.has_position_channels() &&
          (t - joint.offset).norm() > 1e-6 * std::max(1.0, joint.offset.norm()))
        return Error{"the translation" + where +
                     " differs from its OFFSET but the joint has no position channels"};
    }
  return ok_status();
}

Status write_bvh(const std::string& path, const Motion& motion) {
  try {
    if (Status writable = validate_bvh_motion(motion); !writable)
      return Error{path + ": cannot write: " + writable.error()};
    return write_file_atomically(path, format_bvh(motion));
  } catch (const std::exception& e) {
    return Error{path + ": cannot write: " + e.what()};
  }
}

}  // namespace manimo
