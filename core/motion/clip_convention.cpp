#include "core/motion/clip_convention.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/motion/kinematics.h"

namespace manimo {

namespace {

// Z-up (x, y, z) -> Y-up (x, z, -y): a rotation of -90 degrees about X.
Eigen::Matrix3d up_rotation(UpAxis up) {
  Eigen::Matrix3d r = Eigen::Matrix3d::Identity();
  if (up == UpAxis::Z) r << 1, 0, 0, 0, 0, 1, 0, -1, 0;
  return r;
}

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// Fewer joints than a torso, two legs and a head: not a body to measure.
constexpr int kMinBodyJoints = 8;

// The first joint with two or more children (a pelvis), or joint 0.
int body_joint(const Skeleton& sk) {
  std::vector<int> child_count(sk.joints.size(), 0);
  for (const Joint& j : sk.joints)
    if (j.parent >= 0) ++child_count[j.parent];
  for (int j = 0; j < sk.joint_count(); ++j)
    if (child_count[j] >= 2) return j;
  return 0;
}

void apply(Motion& m, const Eigen::Matrix3d& rotation, double scale) {
  const Eigen::Quaterniond q(rotation);
  const Eigen::Quaterniond q_inv = q.conjugate();
  Skeleton skeleton = m.skeleton();
  for (Joint& j : skeleton.joints) {
    j.offset = scale * (rotation * j.offset);
    j.end_site_offset = scale * (rotation * j.end_site_offset);
  }
  m.set_skeleton(std::move(skeleton));
  for (Eigen::Vector3d& t : m.translations) t = scale * (rotation * t);
  for (Eigen::Quaterniond& r : m.rotations) r = (q * r * q_inv).normalized();
}

}  // namespace

Result<ConventionChoice> parse_convention_choice(const std::string& up, const std::string& unit) {
  ConventionChoice c;
  if (up == "y" || up == "Y")
    c.up = UpAxis::Y;
  else if (up == "z" || up == "Z")
    c.up = UpAxis::Z;
  else if (up != "auto" && !up.empty())
    return Error{"--up must be auto, y or z (got '" + up + "')"};
  if (unit == "cm")
    c.unit = LengthUnit::Centimetre;
  else if (unit == "m")
    c.unit = LengthUnit::Metre;
  else if (unit == "in")
    c.unit = LengthUnit::Inch;
  else if (unit != "auto" && !unit.empty())
    return Error{"--unit must be auto, cm, m or in (got '" + unit + "')"};
  return c;
}

const char* up_axis_name(UpAxis up) { return up == UpAxis::Z ? "Z-up" : "Y-up"; }

const char* unit_name(LengthUnit unit) {
  switch (unit) {
    case LengthUnit::Metre:
      return "m";
    case LengthUnit::Inch:
      return "in";
    default:
      return "cm";
  }
}

double centimetres_per_unit(LengthUnit unit) {
  switch (unit) {
    case LengthUnit::Metre:
      return 100.0;
    case LengthUnit::Inch:
      return 2.54;
    default:
      return 1.0;
  }
}

std::string convention_name(const ClipConvention& c) {
  return std::string(up_axis_name(c.up)) + ", " + unit_name(c.unit);
}

ConventionGuess detect_convention(const Motion& motion) {
  const Skeleton& sk = motion.skeleton();
  ConventionGuess guess;
  if (sk.joints.empty()) return guess;
  const int body = body_joint(sk);
  std::vector<char> in_body(sk.joints.size(), 0);
  in_body[body] = 1;
  for (int j = body + 1; j < sk.joint_count(); ++j)
    if (sk.joints[j].parent >= 0 && in_body[sk.joints[j].parent]) in_body[j] = 1;

  Motion rest;
  const Motion* source = &motion;
  if (motion.frame_count == 0) {
    rest = make_rest_motion(sk, 1, motion.frame_time_s);
    source = &rest;
  }
  const int frames = source->frame_count;
  const int samples = std::min(frames, 64);
  std::vector<double> extent_y, extent_z;
  WorldPose pose;
  for (int s = 0; s < samples; ++s) {
    const int f =
        samples == 1 ? 0 : static_cast<int>(std::lround(double(s) * (frames - 1) / (samples - 1)));
    forward_kinematics(*source, f, pose);
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(INFINITY), hi = -lo;
    for (int j = 0; j < sk.joint_count(); ++j) {
      if (!in_body[j]) continue;
      lo = lo.cwiseMin(pose.positions[j]).cwiseMin(pose.end_sites[j]);
      hi = hi.cwiseMax(pose.positions[j]).cwiseMax(pose.end_sites[j]);
    }
    extent_y.push_back(hi.y() - lo.y());
    extent_z.push_back(hi.z() - lo.z());
  }
  const double hy = median(extent_y), hz = median(extent_z);
  guess.height = hy;
  // A chain or a prop says nothing about axes or units: keep the BVH default.
  if (sk.joint_count() < kMinBodyJoints || (body == 0 && sk.children(0).size() < 2)) {
    guess.unit_certain = false;
    return guess;
  }
  // Z-up only when the body is clearly taller along Z (a stride is well under a height).
  guess.convention.up = hz > 1.2 * hy ? UpAxis::Z : UpAxis::Y;
  guess.height = guess.convention.up == UpAxis::Z ? hz : hy;
  const double h = guess.height;
  // A person stands 1 to 2.5 m tall; crouches and children go lower, so the bands meet.
  if (h >= 90 && h <= 400)
    guess.convention.unit = LengthUnit::Centimetre;
  else if (h >= 30 && h < 90)
    guess.convention.unit = LengthUnit::Inch;
  else if (h >= 0.3 && h <= 4)
    guess.convention.unit = LengthUnit::Metre;
  else
    guess.unit_certain = false;
  return guess;
}

Eigen::Matrix3d to_internal_matrix(const ClipConvention& source) {
  return centimetres_per_unit(source.unit) * up_rotation(source.up);
}

void convert_to_internal(Motion& motion, const ClipConvention& source) {
  if (source == ClipConvention{}) return;
  apply(motion, up_rotation(source.up), centimetres_per_unit(source.unit));
}

void convert_from_internal(Motion& motion, const ClipConvention& target) {
  if (target == ClipConvention{}) return;
  apply(motion, up_rotation(target.up).transpose(), 1.0 / centimetres_per_unit(target.unit));
}

}  // namespace manimo
