// Physical quantities of a motion, the handles an animator asks for ("the hand ends here",
// "lift the left foot 30 cm", "walk at 120 cm/s"). Every quantity is measured in the body
// frame at the motion's start: the origin on the floor below the body root (hips) at frame
// 0, +Z the body's facing at frame 0, +Y up, centimetres and seconds. Heights therefore
// stay heights above the floor, and a clip measures the same wherever and whichever way it
// was captured.
//
//   wrist_peak            cm, 3   the right wrist joint at the frame where it is highest
//   wrist_end             cm, 3   the right wrist joint at the last frame
//   foot_clearance_left   cm      highest point of the left foot above its contact height
//   foot_clearance_right  cm      (the lowest point of the foot, per frame, minus its minimum)
//   root_speed            cm/s    horizontal travel of the body root per second
//   cadence               steps/min  how often the feet pass each other
//   turn_rate             deg/s   heading change per second (+ turns from +Z toward +X)
#pragma once
#include <Eigen/Core>
#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "core/motion/motion.h"

namespace manimo {

enum class QuantityId {
  wrist_peak,
  wrist_end,
  foot_clearance_left,
  foot_clearance_right,
  root_speed,
  cadence,
  turn_rate
};
constexpr int kQuantityCount = 7;

// What a quantity is: its name (as --target and the JSON use it), component count and unit,
// and the error within which a target counts as reached (`relative`: a fraction of the
// target's magnitude, else an absolute amount in `unit`).
struct QuantityInfo {
  QuantityId id;
  const char* name;
  int size;
  const char* unit;
  double tolerance;
  bool relative;
};
const std::array<QuantityInfo, kQuantityCount>& quantity_catalogue();
const QuantityInfo& quantity_info(QuantityId id);
// -1 when `name` is not a quantity.
int quantity_index(std::string_view name);
// "wrist_peak, wrist_end, ..." for messages.
std::string quantity_names();

// The joints the quantities read. -1 where the skeleton has no such joint (its quantities
// are then NaN).
struct QuantityJoints {
  int body_root = 0;
  Eigen::Vector3d forward_local = Eigen::Vector3d::UnitZ();
  int wrist = -1;
  int left_foot = -1, right_foot = -1;  // the lowest leaf joint of each leg
};
// From the clips of one skeleton (body root, facing axis and feet as preprocessing finds
// them; the wrist by name).
QuantityJoints quantity_joints_of(const std::vector<const Motion*>& motions);

// All quantities of one motion; NaN where a joint is missing or the motion has < 2 frames.
struct MotionQuantities {
  Eigen::Vector3d wrist_peak = Eigen::Vector3d::Constant(NAN);
  Eigen::Vector3d wrist_end = Eigen::Vector3d::Constant(NAN);
  double foot_clearance_left = NAN, foot_clearance_right = NAN;
  double root_speed = NAN, cadence = NAN, turn_rate = NAN;
  int wrist_peak_frame = -1;

  // The components of one quantity (size quantity_info(id).size).
  std::vector<double> values(QuantityId id) const;
};

// Which quantities to measure (the solver asks only for its targets' ones; a wrist-only
// measurement skips the legs' kinematics).
using QuantityMask = std::array<bool, kQuantityCount>;
QuantityMask all_quantities();

struct QuantityOptions {
  // The motion is one cycle of a loop (a walk space): speed, cadence and turn rate count
  // the step from the last frame back to the first.
  bool cyclic = false;
  QuantityMask mask = all_quantities();
};

MotionQuantities measure_quantities(const Motion& motion, const QuantityJoints& joints,
                                    const QuantityOptions& options = {});

// World position -> the body frame at the motion's start, and back (for a correction that
// moves a joint to a target given in the body frame).
struct BodyStartFrame {
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();  // on the floor: y = 0
  double heading_rad = 0;
  Eigen::Vector3d to_body(const Eigen::Vector3d& world) const;
  Eigen::Vector3d to_world(const Eigen::Vector3d& body) const;
  Eigen::Vector3d direction_to_world(const Eigen::Vector3d& body) const;
};
BodyStartFrame body_start_frame(const Motion& motion, const QuantityJoints& joints);

}  // namespace manimo
