#include "core/prep/common_frame.h"

#include <algorithm>
#include <cctype>
#include <cmath>

#include "core/motion/kinematics.h"
#include "core/prep/body_root.h"

namespace manimo {

namespace {
constexpr double kPi = 3.14159265358979323846;

bool joint_varies(const std::vector<const Motion*>& motions, int j) {
  const Eigen::Quaterniond& q0 = motions[0]->rotation(0, j);
  const Eigen::Vector3d& t0 = motions[0]->translation(0, j);
  for (const Motion* m : motions)
    for (int f = 0; f < m->frame_count; ++f) {
      if (1.0 - std::abs(m->rotation(f, j).dot(q0)) > 1e-12) return true;
      if ((m->translation(f, j) - t0).norm() > 1e-6) return true;
    }
  return false;
}

// +1 for a left-side name, -1 for right, 0 when the name does not say.
int side_of_name(const std::string& name) {
  std::string lower;
  for (char c : name) lower += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (lower.find("left") != std::string::npos) return 1;
  if (lower.find("right") != std::string::npos) return -1;
  // Tokens split at non-letters: "Toes_L", "l_foot", "foot.R".
  std::vector<std::string> tokens(1);
  for (char c : lower) {
    if (std::isalpha(static_cast<unsigned char>(c)))
      tokens.back() += c;
    else if (!tokens.back().empty())
      tokens.emplace_back();
  }
  for (const std::string& t : tokens) {
    if (t == "l") return 1;
    if (t == "r") return -1;
  }
  return 0;
}

// Ancestors of j up to (excluding) stop, nearest first, starting with j itself.
std::vector<int> chain_to(const Skeleton& s, int j, int stop) {
  std::vector<int> out;
  for (int p = j; p >= 0 && p != stop; p = s.joints[p].parent) out.push_back(p);
  return out;
}

int side_of_chain(const Skeleton& s, int foot, int body_root) {
  for (int j : chain_to(s, foot, body_root)) {
    const int side = side_of_name(s.joints[j].name);
    if (side != 0) return side;
  }
  return 0;
}

bool is_below(const Skeleton& s, int j, int ancestor) {
  for (int p = s.joints[j].parent; p >= 0; p = s.joints[p].parent)
    if (p == ancestor) return true;
  return false;
}

Eigen::Vector3d horizontal(Eigen::Vector3d v) {
  v.y() = 0;
  return v;
}

Eigen::Vector3d perpendicular_unit(const Eigen::Vector3d& v, const Eigen::Vector3d& up) {
  Eigen::Vector3d p = v - v.dot(up) * up;
  return p.norm() > 1e-9 ? Eigen::Vector3d(p.normalized()) : Eigen::Vector3d::Zero();
}
}  // namespace

int find_body_root(const std::vector<const Motion*>& motions) {
  if (motions.empty() || motions[0]->frame_count == 0) return 0;
  const Skeleton& s = motions[0]->skeleton();
  int best = -1;
  for (int j = 0; j < s.joint_count(); ++j)
    if ((best < 0 || s.depth(j) < s.depth(best)) && joint_varies(motions, j)) best = j;
  return best < 0 ? 0 : best;
}

BodyLayout analyse_body(const std::vector<const Motion*>& motions) {
  BodyLayout body;
  if (motions.empty() || motions[0]->frame_count == 0) return body;
  const Motion& m0 = *motions[0];
  const Skeleton& s = m0.skeleton();
  body.body_root = vote_body_root(motions).body_root;  // one odd clip cannot move it
  const int root = body.body_root;
  const int n = m0.frame_count;
  const int jc = s.joint_count();

  // World poses of the first clip, and the body root's up axis in its own frame.
  std::vector<WorldPose> poses(n);
  Eigen::Vector3d up_sum = Eigen::Vector3d::Zero();
  for (int f = 0; f < n; ++f) {
    forward_kinematics(m0, f, poses[f]);
    up_sum += poses[f].orientations[root].conjugate() * Eigen::Vector3d::UnitY();
  }
  body.up_local = up_sum.normalized();

  // Feet: the two lowest leaves below the body root (mean height over the first clip).
  std::vector<std::pair<double, int>> leaves;
  for (int j = 0; j < jc; ++j) {
    if (!is_below(s, j, root) || !s.children(j).empty()) continue;
    double y = 0;
    for (int f = 0; f < n; ++f) y += poses[f].positions[j].y();
    leaves.push_back({y / n, j});
  }
  std::sort(leaves.begin(), leaves.end());
  int foot_a = -1, foot_b = -1;
  if (leaves.size() >= 2) {
    foot_a = leaves[0].second;
    foot_b = leaves[1].second;
  }

  const int side_a = foot_a >= 0 ? side_of_chain(s, foot_a, root) : 0;
  const int side_b = foot_b >= 0 ? side_of_chain(s, foot_b, root) : 0;
  Eigen::Vector3d forward = Eigen::Vector3d::Zero();
  if (side_a != 0 && side_a == -side_b) {
    body.left_foot = side_a > 0 ? foot_a : foot_b;
    body.right_foot = side_a > 0 ? foot_b : foot_a;
    // The hips: the first joints where the two leg chains part.
    std::vector<int> cl = chain_to(s, body.left_foot, root);
    std::vector<int> cr = chain_to(s, body.right_foot, root);
    while (cl.size() > 1 && cr.size() > 1 && cl.back() == cr.back()) {
      cl.pop_back();
      cr.pop_back();
    }
    const int hip_l = cl.back(), hip_r = cr.back();
    Eigen::Vector3d left = Eigen::Vector3d::Zero();
    for (int f = 0; f < n; ++f)
      left += poses[f].orientations[root].conjugate() *
              (poses[f].positions[hip_l] - poses[f].positions[hip_r]);
    // Facing +Z with Y up, the body's left is +X: forward = left x up.
    forward = perpendicular_unit(left.cross(body.up_local), body.up_local);
    if (forward.norm() > 0) body.forward_source = "hips";
  }
  // Mean travel direction in the body root's frame, over all clips (weighted by distance).
  Eigen::Vector3d travel = Eigen::Vector3d::Zero();
  double path = 0, duration_s = 0, height_sum = 0;
  int pairs = 0;
  for (const Motion* m : motions) {
    duration_s += m->frame_count * m->frame_time_s;
    const RigidTransform parent = parent_world_transform(*m, root);
    for (int f = 0; f + 1 < m->frame_count; ++f) {
      const RigidTransform a = body_root_world(*m, root, parent, f);
      const RigidTransform b = body_root_world(*m, root, parent, f + 1);
      const Eigen::Vector3d v = horizontal(b.translation - a.translation);
      travel += a.rotation.conjugate() * v;
      path += v.norm();
      height_sum += a.translation.y();
      ++pairs;
    }
  }
  // Travelling means a mean speed of at least 10 % of the body root's height per second
  // (a standing clip drifts far less), mostly in one direction.
  const double mean_height = std::abs(height_sum) / std::max(1, pairs);
  const bool travels = path > 0.1 * mean_height * duration_s && travel.norm() > 0.3 * path;
  const Eigen::Vector3d travel_dir =
      travels ? perpendicular_unit(travel, body.up_local) : Eigen::Vector3d::Zero();
  if (forward.norm() > 0 && travel_dir.norm() > 0) {
    // The hip axis is only as square as the markers were placed: when the set walks, let
    // forward be the mean walking direction, if that is within 30 degrees of the hips' forward.
    const double angle =
        std::atan2(forward.cross(travel_dir).dot(body.up_local), forward.dot(travel_dir));
    if (std::abs(angle) < kPi / 6) {
      forward = travel_dir;
      body.forward_source = "hips+travel";
    }
  }
  if (forward.norm() == 0 && travel_dir.norm() > 0) {
    forward = travel_dir;
    body.forward_source = "travel";
  }
  if (forward.norm() == 0) {
    forward = perpendicular_unit(Eigen::Vector3d::UnitZ(), body.up_local);
    if (forward.norm() == 0) forward = perpendicular_unit(Eigen::Vector3d::UnitX(), body.up_local);
    body.forward_source = "default";
  }
  body.forward_local = forward;

  if (body.left_foot < 0 && foot_a >= 0) {
    // Sides from geometry: the body's left is up x forward.
    double side = 0;
    for (int f = 0; f < n; ++f) {
      const Eigen::Quaterniond& r = poses[f].orientations[root];
      const Eigen::Vector3d left_world = (r * body.up_local).cross(r * body.forward_local);
      side += left_world.dot(poses[f].positions[foot_a] - poses[f].positions[foot_b]);
    }
    body.left_foot = side >= 0 ? foot_a : foot_b;
    body.right_foot = side >= 0 ? foot_b : foot_a;
  }
  return body;
}

void move_to_common_frame(Motion& motion, int body_root, double heading_rad,
                          const Eigen::Vector2d& start_xz) {
  const RigidTransform p = parent_world_transform(motion, body_root);
  const Eigen::Quaterniond turn = yaw_rotation(-heading_rad);
  const Eigen::Vector3d c(start_xz.x(), 0, start_xz.y());
  const Eigen::Quaterniond pinv = p.rotation.conjugate();
  for (int f = 0; f < motion.frame_count; ++f) {
    Eigen::Quaterniond& q = motion.rotation(f, body_root);
    Eigen::Vector3d& t = motion.translation(f, body_root);
    const Eigen::Vector3d world_t = p.translation + p.rotation * t;
    q = (pinv * turn * p.rotation * q).normalized();
    t = pinv * (turn * (world_t - c) - p.translation);
  }
}

double clip_facing_rad(const Motion& motion, const BodyLayout& body, bool whole_clip) {
  const std::vector<double> h = body_headings_rad(motion, body.body_root, body.forward_local);
  const int first = std::max(1, static_cast<int>(std::lround(0.5 / motion.frame_time_s)));
  const int end = whole_clip ? motion.frame_count : std::min(motion.frame_count, first);
  return mean_heading_rad(h, 0, end);
}

void to_common_frame(Motion& motion, const BodyLayout& body, bool whole_clip) {
  if (motion.frame_count == 0) return;
  const RigidTransform parent = parent_world_transform(motion, body.body_root);
  const Eigen::Vector3d start = body_root_world(motion, body.body_root, parent, 0).translation;
  move_to_common_frame(motion, body.body_root, clip_facing_rad(motion, body, whole_clip),
                       Eigen::Vector2d(start.x(), start.z()));
}

}  // namespace manimo
