#include "core/eval/motion_metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/motion/body_frame.h"
#include "core/motion/kinematics.h"

namespace manimo {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// The body root and the joints below it (parents come before children in a skeleton).
std::vector<int> subtree(const Skeleton& s, int root) {
  std::vector<int> out;
  std::vector<bool> in(s.joint_count(), false);
  for (int j = 0; j < s.joint_count(); ++j)
    if (j == root || (s.joints[j].parent >= 0 && in[s.joints[j].parent])) {
      in[j] = true;
      out.push_back(j);
    }
  return out;
}

double frame_distance(const BodyFramePositions& a, int fa, const BodyFramePositions& b, int fb) {
  double sum = 0;
  for (int j = 0; j < a.joints; ++j) sum += (a.at(fa, j) - b.at(fb, j)).norm();
  return sum / a.joints;
}

// Subsequence DTW of candidate frames (in the order `order`) against the whole target.
JointErrorMatch match_once(const BodyFramePositions& c, const std::vector<int>& order,
                           const BodyFramePositions& t) {
  const int n = static_cast<int>(order.size()), m = t.frames;
  // State: (candidate frame i, target frame j, whether the last step held j).
  std::vector<double> g(static_cast<size_t>(n) * m * 2, kInf);
  std::vector<int> from(g.size(), -1);
  auto idx = [&](int i, int j, int held) { return (static_cast<size_t>(i) * m + j) * 2 + held; };
  for (int j = 0; j < m; ++j) g[idx(0, j, 0)] = frame_distance(c, order[0], t, j);
  for (int i = 1; i < n; ++i)
    for (int j = 0; j < m; ++j) {
      const double d = frame_distance(c, order[i], t, j);
      // Held: the target stays at j, allowed only after a move.
      if (g[idx(i - 1, j, 0)] < kInf) {
        g[idx(i, j, 1)] = g[idx(i - 1, j, 0)] + d;
        from[idx(i, j, 1)] = static_cast<int>(idx(i - 1, j, 0));
      }
      double best = kInf;
      int arg = -1;
      for (int step = 1; step <= 2; ++step) {
        if (j - step < 0) continue;
        for (int held = 0; held < 2; ++held) {
          const double v = g[idx(i - 1, j - step, held)];
          if (v < best) best = v, arg = static_cast<int>(idx(i - 1, j - step, held));
        }
      }
      if (arg >= 0) {
        g[idx(i, j, 0)] = best + d;
        from[idx(i, j, 0)] = arg;
      }
    }
  JointErrorMatch r;
  double best = kInf;
  int end = -1;
  for (int j = 0; j < m; ++j)
    for (int held = 0; held < 2; ++held)
      if (g[idx(n - 1, j, held)] < best)
        best = g[idx(n - 1, j, held)], end = static_cast<int>(idx(n - 1, j, held));
  if (end < 0) {
    r.error = kInf;
    return r;
  }
  r.error = best / n;
  r.target_end = (end / 2) % m;
  int k = end;
  while (from[k] >= 0) k = from[k];
  r.target_begin = (k / 2) % m;
  return r;
}

// Whole-target fallback: each candidate frame matched to the target frame at the same
// relative time.
JointErrorMatch match_uniform(const BodyFramePositions& c, const std::vector<int>& order,
                              const BodyFramePositions& t) {
  JointErrorMatch r;
  const int n = static_cast<int>(order.size());
  double sum = 0;
  for (int i = 0; i < n; ++i) {
    const int j = n > 1 ? static_cast<int>(std::lround(double(i) * (t.frames - 1) / (n - 1))) : 0;
    sum += frame_distance(c, order[i], t, j);
  }
  r.error = sum / n;
  r.target_end = t.frames - 1;
  return r;
}

}  // namespace

BodyFramePositions body_frame_positions(const Motion& motion, const BodyRoot& body, int begin,
                                        int end) {
  if (end < 0) end = motion.frame_count;
  BodyFramePositions out;
  const std::vector<int> joints = subtree(motion.skeleton(), body.joint);
  out.frames = std::max(0, end - begin);
  out.joints = static_cast<int>(joints.size());
  out.positions.resize(static_cast<size_t>(out.frames) * out.joints);
  const std::vector<double> heading = body_headings_rad(motion, body.joint, body.forward_local);
  WorldPose pose;
  for (int f = begin; f < end; ++f) {
    forward_kinematics(motion, f, pose);
    Eigen::Vector3d origin = pose.positions[body.joint];
    origin.y() = 0;
    const Eigen::Quaterniond unturn = yaw_rotation(-heading[f]);
    for (int j = 0; j < out.joints; ++j)
      out.positions[static_cast<size_t>(f - begin) * out.joints + j] =
          unturn * (pose.positions[joints[j]] - origin);
  }
  return out;
}

JointErrorMatch subsequence_joint_error(const BodyFramePositions& candidate,
                                        const BodyFramePositions& target, bool cyclic) {
  JointErrorMatch best;
  best.error = kInf;
  const int n = candidate.frames;
  if (n == 0 || target.frames == 0 || candidate.joints != target.joints) return best;
  const bool fits = 2 * (target.frames - 1) >= n - 1 || target.frames >= (n + 1) / 2;
  // A loop may start anywhere: try eight evenly spaced starts.
  const int shifts = cyclic ? n : 1;
  const int stride = cyclic ? std::max(1, n / 8) : 1;
  for (int s = 0; s < shifts; s += stride) {
    std::vector<int> order(n);
    for (int i = 0; i < n; ++i) order[i] = (i + s) % n;
    JointErrorMatch r =
        fits ? match_once(candidate, order, target) : match_uniform(candidate, order, target);
    if (!(r.error < kInf)) r = match_uniform(candidate, order, target);
    r.candidate_shift = s;
    if (r.error < best.error) best = r;
  }
  return best;
}

double mean_joint_acceleration(const BodyFramePositions& p, double frame_time_s, bool loop) {
  const int n = p.frames;
  if (n < 3 || p.joints == 0) return 0;
  double sum = 0;
  int count = 0;
  const int first = loop ? 0 : 1, last = loop ? n - 1 : n - 2;
  for (int f = first; f <= last; ++f) {
    const int a = (f - 1 + n) % n, b = (f + 1) % n;
    for (int j = 0; j < p.joints; ++j) sum += (p.at(b, j) - 2 * p.at(f, j) + p.at(a, j)).norm();
    count += p.joints;
  }
  return sum / count / (frame_time_s * frame_time_s);
}

double mean_world_joint_acceleration(const Motion& motion, const BodyRoot& body, int begin, int end,
                                     bool loop) {
  const std::vector<int> joints = subtree(motion.skeleton(), body.joint);
  BodyFramePositions p;
  p.frames = std::max(0, end - begin);
  p.joints = static_cast<int>(joints.size());
  p.positions.resize(static_cast<size_t>(p.frames) * p.joints);
  WorldPose pose;
  for (int f = begin; f < end; ++f) {
    forward_kinematics(motion, f, pose);
    for (int j = 0; j < p.joints; ++j)
      p.positions[static_cast<size_t>(f - begin) * p.joints + j] = pose.positions[joints[j]];
  }
  if (loop && p.frames > 1) {
    // A loop travels: continue the last frame by the cycle's displacement, not back to 0.
    const Eigen::Vector3d shift =
        p.at(p.frames - 1, 0) - p.at(0, 0) + (p.at(p.frames - 1, 0) - p.at(p.frames - 2, 0));
    double sum = 0;
    int count = 0;
    const int n = p.frames;
    for (int f = 0; f < n; ++f) {
      for (int j = 0; j < p.joints; ++j) {
        const Eigen::Vector3d prev =
            f == 0 ? Eigen::Vector3d(p.at(n - 1, j) - shift) : p.at(f - 1, j);
        const Eigen::Vector3d next =
            f == n - 1 ? Eigen::Vector3d(p.at(0, j) + shift) : p.at(f + 1, j);
        sum += (next - 2 * p.at(f, j) + prev).norm();
      }
      count += p.joints;
    }
    return sum / count / (motion.frame_time_s * motion.frame_time_s);
  }
  return mean_joint_acceleration(p, motion.frame_time_s, false);
}

WarpRate warp_rate(const std::vector<double>& warp, double closing) {
  WarpRate r;
  std::vector<double> steps;
  for (size_t k = 1; k < warp.size(); ++k) steps.push_back(warp[k] - warp[k - 1]);
  if (closing >= 0 && !warp.empty()) steps.push_back(closing - warp.back());
  if (steps.empty()) return r;
  double total = 0;
  for (double s : steps) total += s;
  r.mean_step = total / steps.size();
  if (!(r.mean_step > 0)) return r;
  r.min_ratio = kInf, r.max_ratio = -kInf;
  for (double s : steps) {
    const double ratio = s / r.mean_step;
    r.min_ratio = std::min(r.min_ratio, ratio);
    r.max_ratio = std::max(r.max_ratio, ratio);
    if (ratio < 0.6) ++r.frozen;
    if (ratio > 1.6) ++r.skipped;
  }
  return r;
}

double foot_skating_speed(const Motion& motion, int foot, int begin, int end, double contact_cm) {
  if (foot < 0 || end - begin < 2) return 0;
  std::vector<Eigen::Vector3d> p(end - begin);
  WorldPose pose;
  double lowest = kInf;
  for (int f = begin; f < end; ++f) {
    forward_kinematics(motion, f, pose);
    p[f - begin] = pose.positions[foot];
    lowest = std::min(lowest, p[f - begin].y());
  }
  double sum = 0;
  int count = 0;
  for (size_t k = 1; k < p.size(); ++k)
    if (p[k].y() <= lowest + contact_cm && p[k - 1].y() <= lowest + contact_cm) {
      Eigen::Vector3d d = p[k] - p[k - 1];
      d.y() = 0;
      sum += d.norm() / motion.frame_time_s;
      ++count;
    }
  return count ? sum / count : 0.0;
}

double loop_seam_ratio(const BodyFramePositions& p) {
  const int n = p.frames;
  if (n < 3) return 0;
  auto step = [&](int a, int b) {
    double s = 0;
    for (int j = 0; j < p.joints; ++j) s += (p.at(b, j) - p.at(a, j)).norm();
    return s / p.joints;
  };
  const double around = 0.5 * (step(n - 2, n - 1) + step(0, 1));
  return around > 0 ? step(n - 1, 0) / around : 0.0;
}

double root_speed(const Motion& motion, const BodyRoot& body, int first, int last) {
  if (last <= first) return 0;
  WorldPose a, b;
  forward_kinematics(motion, first, a);
  forward_kinematics(motion, last, b);
  Eigen::Vector3d d = b.positions[body.joint] - a.positions[body.joint];
  d.y() = 0;
  return d.norm() / ((last - first) * motion.frame_time_s);
}

}  // namespace manimo
