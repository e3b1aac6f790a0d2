#include "core/control/quantities.h"

#include <algorithm>
#include <cmath>

#include "core/motion/body_frame.h"
#include "core/motion/body_joints.h"
#include "core/prep/common_frame.h"

namespace manimo {

namespace {

constexpr double kPi = 3.14159265358979323846;

const std::array<QuantityInfo, kQuantityCount> kCatalogue = {{
    {QuantityId::wrist_peak, "wrist_peak", 3, "cm", 2.0, false},
    {QuantityId::wrist_end, "wrist_end", 3, "cm", 2.0, false},
    {QuantityId::foot_clearance_left, "foot_clearance_left", 1, "cm", 2.0, false},
    {QuantityId::foot_clearance_right, "foot_clearance_right", 1, "cm", 2.0, false},
    {QuantityId::root_speed, "root_speed", 1, "cm/s", 0.03, true},
    {QuantityId::cadence, "cadence", 1, "steps/min", 0.03, true},
    {QuantityId::turn_rate, "turn_rate", 1, "deg/s", 2.0, false},
}};

bool wants(const QuantityMask& m, QuantityId id) { return m[static_cast<int>(id)]; }

// World positions of a few joints, frame by frame, without the rest of the skeleton.
class JointTracker {
 public:
  JointTracker(const Motion& m, const std::vector<int>& wanted) : m_(m) {
    std::vector<bool> need(m.joint_count(), false);
    for (int j : wanted)
      for (int k = j; k >= 0; k = m.skeleton().joints[k].parent) need[k] = true;
    for (int j = 0; j < m.joint_count(); ++j)
      if (need[j]) order_.push_back(j);
    pos_.resize(m.joint_count());
    rot_.resize(m.joint_count());
  }
  void pose(int frame) {
    for (int j : order_) {
      const int p = m_.skeleton().joints[j].parent;
      const Eigen::Quaterniond& r = m_.rotation(frame, j);
      const Eigen::Vector3d& t = m_.translation(frame, j);
      if (p < 0) {
        rot_[j] = r, pos_[j] = t;
      } else {
        pos_[j] = pos_[p] + rot_[p] * t;
        rot_[j] = rot_[p] * r;
      }
    }
  }
  const Eigen::Vector3d& position(int j) const { return pos_[j]; }
  const Eigen::Quaterniond& orientation(int j) const { return rot_[j]; }
  Eigen::Vector3d end_site(int j) const {
    return pos_[j] + rot_[j] * m_.skeleton().joints[j].end_site_offset;
  }

 private:
  const Motion& m_;
  std::vector<int> order_;
  std::vector<Eigen::Vector3d> pos_;
  std::vector<Eigen::Quaterniond> rot_;
};

// The lowest point of a foot: its leaf joint, the leaf's End Site and the ankle above it.
double foot_low_point(const JointTracker& t, const Skeleton& s, int foot) {
  double y = t.position(foot).y();
  if (s.joints[foot].has_end_site) y = std::min(y, t.end_site(foot).y());
  const int ankle = s.joints[foot].parent;
  if (ankle >= 0) y = std::min(y, t.position(ankle).y());
  return y;
}

// Sign changes of `signal` that cross a band of +-band (hysteresis, so a standing body's
// jitter counts nothing); on a loop the last sample is followed by the first.
int band_crossings(const std::vector<double>& signal, double band, bool loop) {
  const int n = static_cast<int>(signal.size());
  int start = -1;
  for (int i = 0; i < n && start < 0; ++i)
    if (std::abs(signal[i]) > band) start = i;
  if (start < 0) return 0;
  int state = signal[start] > 0 ? 1 : -1, crossings = 0;
  const int count = loop ? n : n - start;
  for (int k = 1; k <= count; ++k) {
    const int i = loop ? (start + k) % n : start + k;
    if (i >= n) break;
    if (state > 0 && signal[i] < -band) state = -1, ++crossings;
    if (state < 0 && signal[i] > band) state = 1, ++crossings;
  }
  return crossings;
}

}  // namespace

const std::array<QuantityInfo, kQuantityCount>& quantity_catalogue() { return kCatalogue; }

const QuantityInfo& quantity_info(QuantityId id) { return kCatalogue[static_cast<int>(id)]; }

int quantity_index(std::string_view name) {
  for (int i = 0; i < kQuantityCount; ++i)
    if (name == kCatalogue[i].name) return i;
  return -1;
}

std::string quantity_names() {
  std::string s;
  for (const QuantityInfo& q : kCatalogue) s += (s.empty() ? "" : ", ") + std::string(q.name);
  return s;
}

QuantityMask all_quantities() {
  QuantityMask m;
  m.fill(true);
  return m;
}

std::vector<double> MotionQuantities::values(QuantityId id) const {
  switch (id) {
    case QuantityId::wrist_peak:
      return {wrist_peak.x(), wrist_peak.y(), wrist_peak.z()};
    case QuantityId::wrist_end:
      return {wrist_end.x(), wrist_end.y(), wrist_end.z()};
    case QuantityId::foot_clearance_left:
      return {foot_clearance_left};
    case QuantityId::foot_clearance_right:
      return {foot_clearance_right};
    case QuantityId::root_speed:
      return {root_speed};
    case QuantityId::cadence:
      return {cadence};
    case QuantityId::turn_rate:
      return {turn_rate};
  }
  return {};
}

QuantityJoints quantity_joints_of(const std::vector<const Motion*>& motions) {
  QuantityJoints j;
  if (motions.empty() || !motions[0]) return j;
  const BodyLayout layout = analyse_body(motions);
  j.body_root = layout.body_root;
  j.forward_local = layout.forward_local;
  j.left_foot = layout.left_foot;
  j.right_foot = layout.right_foot;
  j.wrist = right_wrist_joint(motions[0]->skeleton());
  return j;
}

Eigen::Vector3d BodyStartFrame::to_body(const Eigen::Vector3d& world) const {
  return yaw_rotation(-heading_rad) * (world - origin);
}
Eigen::Vector3d BodyStartFrame::to_world(const Eigen::Vector3d& body) const {
  return yaw_rotation(heading_rad) * body + origin;
}
Eigen::Vector3d BodyStartFrame::direction_to_world(const Eigen::Vector3d& body) const {
  return yaw_rotation(heading_rad) * body;
}

BodyStartFrame body_start_frame(const Motion& motion, const QuantityJoints& joints) {
  BodyStartFrame f;
  if (motion.frame_count < 1 || joints.body_root >= motion.joint_count()) return f;
  JointTracker t(motion, {joints.body_root});
  t.pose(0);
  f.origin = t.position(joints.body_root);
  f.origin.y() = 0;
  f.heading_rad = heading_of(t.orientation(joints.body_root), joints.forward_local);
  return f;
}

MotionQuantities measure_quantities(const Motion& m, const QuantityJoints& joints,
                                    const QuantityOptions& options) {
  MotionQuantities q;
  const int n = m.frame_count;
  const int jc = m.joint_count();
  const auto valid = [jc](int j) { return j >= 0 && j < jc; };
  if (n < 2 || !valid(joints.body_root)) return q;
  const QuantityMask& mask = options.mask;
  const bool wrist = valid(joints.wrist) &&
                     (wants(mask, QuantityId::wrist_peak) || wants(mask, QuantityId::wrist_end));
  const bool feet_wanted = wants(mask, QuantityId::foot_clearance_left) ||
                           wants(mask, QuantityId::foot_clearance_right) ||
                           wants(mask, QuantityId::cadence);
  const bool feet = feet_wanted && valid(joints.left_foot) && valid(joints.right_foot);
  const bool root = wants(mask, QuantityId::root_speed) || wants(mask, QuantityId::turn_rate);

  std::vector<int> tracked = {joints.body_root};
  if (wrist) tracked.push_back(joints.wrist);
  if (feet) tracked.push_back(joints.left_foot), tracked.push_back(joints.right_foot);
  JointTracker t(m, tracked);

  BodyStartFrame frame;
  double peak_y = -INFINITY;
  std::vector<double> left_low, right_low, stride, heading;
  std::vector<Eigen::Vector3d> root_pos;
  if (feet) left_low.reserve(n), right_low.reserve(n), stride.reserve(n);
  for (int f = 0; f < n; ++f) {
    t.pose(f);
    const double h = heading_of(t.orientation(joints.body_root), joints.forward_local);
    if (f == 0) {
      frame.origin = t.position(joints.body_root);
      frame.origin.y() = 0;
      frame.heading_rad = h;
    }
    if (root || feet) {
      // Unwrapped, so a turning clip's heading never jumps by 2 pi between frames.
      double u = h;
      if (!heading.empty()) {
        const double prev = heading.back();
        u = prev + std::remainder(h - prev, 2 * kPi);
      }
      heading.push_back(u);
      root_pos.push_back(t.position(joints.body_root));
    }
    if (wrist) {
      const Eigen::Vector3d w = t.position(joints.wrist);
      if (w.y() > peak_y) peak_y = w.y(), q.wrist_peak = w, q.wrist_peak_frame = f;
      if (f == n - 1) q.wrist_end = w;
    }
    if (feet) {
      left_low.push_back(foot_low_point(t, m.skeleton(), joints.left_foot));
      right_low.push_back(foot_low_point(t, m.skeleton(), joints.right_foot));
      // The left foot's lead over the right along the current facing.
      const Eigen::Vector3d lead = t.position(joints.left_foot) - t.position(joints.right_foot);
      stride.push_back(lead.x() * std::sin(heading.back()) + lead.z() * std::cos(heading.back()));
    }
  }
  if (wrist) {
    q.wrist_peak = frame.to_body(q.wrist_peak);
    q.wrist_end = frame.to_body(q.wrist_end);
  }
  // A loop's duration includes the step from its last frame back to its first.
  const double duration_s = (options.cyclic ? n : n - 1) * m.frame_time_s;
  if (feet) {
    const auto clearance = [](const std::vector<double>& low) {
      const auto [lo, hi] = std::minmax_element(low.begin(), low.end());
      return *hi - *lo;
    };
    q.foot_clearance_left = clearance(left_low);
    q.foot_clearance_right = clearance(right_low);
    // A step is the feet passing each other; 5 cm of hysteresis ignores a standing sway.
    double mean = 0;
    for (double s : stride) mean += s / n;
    for (double& s : stride) s -= mean;
    q.cadence = 60.0 * band_crossings(stride, 5.0, options.cyclic) / duration_s;
  }
  if (root) {
    Eigen::Vector3d travel = root_pos.back() - root_pos.front();
    double turn = heading.back() - heading.front();
    if (options.cyclic) {
      travel += root_pos[n - 1] - root_pos[n - 2];
      turn += heading[n - 1] - heading[n - 2];
    }
    travel.y() = 0;
    q.root_speed = travel.norm() / duration_s;
    q.turn_rate = turn * 180.0 / kPi / duration_s;
  }
  if (!wants(mask, QuantityId::wrist_peak)) q.wrist_peak.setConstant(NAN);
  if (!wants(mask, QuantityId::wrist_end)) q.wrist_end.setConstant(NAN);
  if (!wants(mask, QuantityId::foot_clearance_left)) q.foot_clearance_left = NAN;
  if (!wants(mask, QuantityId::foot_clearance_right)) q.foot_clearance_right = NAN;
  if (!wants(mask, QuantityId::cadence)) q.cadence = NAN;
  if (!wants(mask, QuantityId::root_speed)) q.root_speed = NAN;
  if (!wants(mask, QuantityId::turn_rate)) q.turn_rate = NAN;
  return q;
}

}  // namespace manimo
