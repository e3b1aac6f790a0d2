#include "core/prep/cycle.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/motion/kinematics.h"

namespace manimo {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0;
  const size_t k = std::min(v.size() - 1, static_cast<size_t>(p * (v.size() - 1) + 0.5));
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return v[k];
}

// Mean squared pose distance between two random steady frames: 2 * variance.
double steady_spread(const PoseTrack& track, const std::vector<char>& steady) {
  Eigen::VectorXd mean = Eigen::VectorXd::Zero(track.frames.rows());
  int count = 0;
  for (int f = 0; f < track.frame_count(); ++f)
    if (steady[f]) {
      mean += track.frames.col(f);
      ++count;
    }
  if (count == 0) return 0;
  mean /= count;
  double var = 0;
  for (int f = 0; f < track.frame_count(); ++f)
    if (steady[f]) var += (track.frames.col(f) - mean).squaredNorm();
  return 2 * var / count;
}
}  // namespace

std::vector<char> steady_frames(const Motion& motion, int body_root) {
  const int n = motion.frame_count;
  std::vector<char> steady(n, 1);
  if (n < 3) return steady;
  const RigidTransform parent = parent_world_transform(motion, body_root);
  std::vector<Eigen::Vector3d> p(n);
  for (int f = 0; f < n; ++f) p[f] = body_root_world(motion, body_root, parent, f).translation;
  std::vector<double> speed(n, 0.0);
  for (int f = 0; f + 1 < n; ++f) {
    Eigen::Vector3d d = p[f + 1] - p[f];
    d.y() = 0;
    speed[f] = d.norm() / motion.frame_time_s;
  }
  speed[n - 1] = speed[n - 2];
  // Box average over about one second.
  const int half = std::max(1, static_cast<int>(std::lround(0.5 / motion.frame_time_s)));
  std::vector<double> smooth(n);
  std::vector<double> prefix(n + 1, 0.0);
  for (int f = 0; f < n; ++f) prefix[f + 1] = prefix[f] + speed[f];
  for (int f = 0; f < n; ++f) {
    const int a = std::max(0, f - half), b = std::min(n, f + half + 1);
    smooth[f] = (prefix[b] - prefix[a]) / (b - a);
  }
  const double high = percentile(smooth, 0.8);
  // Barely travelling (less than 5 % of the body root's height per second): all steady.
  const double height = std::max(1e-9, std::abs(p[0].y()));
  if (high < 0.05 * height) return steady;
  for (int f = 0; f < n; ++f) steady[f] = smooth[f] >= 0.6 * high;
  return steady;
}

std::vector<double> period_curve(const PoseTrack& track, const std::vector<char>& steady, int t_min,
                                 int t_max) {
  const int n = track.frame_count();
  std::vector<double> curve;
  for (int lag = t_min; lag <= t_max; ++lag) {
    double sum = 0;
    int count = 0;
    for (int t = 0; t + lag < n; ++t) {
      if (!steady[t] || !steady[t + lag]) continue;
      sum += (track.frames.col(t) - track.frames.col(t + lag)).squaredNorm();
      ++count;
    }
    curve.push_back(count >= lag && count > 0 ? sum / count : kInf);
  }
  return curve;
}

std::vector<double> gait_phase_signal(const Motion& motion, const BodyLayout& body) {
  std::vector<double> g;
  if (body.left_foot < 0 || body.right_foot < 0) return g;
  g.resize(motion.frame_count);
  WorldPose pose;
  for (int f = 0; f < motion.frame_count; ++f) {
    forward_kinematics(motion, f, pose);
    Eigen::Vector3d fw = pose.orientations[body.body_root] * body.forward_local;
    fw.y() = 0;
    if (fw.norm() > 1e-12) fw.normalize();
    g[f] = fw.dot(pose.positions[body.left_foot] - pose.positions[body.right_foot]);
  }
  return g;
}

int closing_cycle_length(const PoseTrack& track, int begin, double period_frames) {
  const int n = track.frame_count();
  const int lo = std::max(2, static_cast<int>(std::floor(0.85 * period_frames)));
  const int hi = static_cast<int>(std::ceil(1.15 * period_frames));
  int best = 0;
  double best_cost = kInf;
  for (int len = lo; len <= hi && begin + len < n; ++len) {
    double cost = 0;
    int count = 0;
    for (int k = -1; k <= 1; ++k) {
      const int a = begin + k, b = begin + len + k;
      if (a < 0 || b >= n) continue;
      cost += (track.frames.col(a) - track.frames.col(b)).squaredNorm();
      ++count;
    }
    cost /= count;
    if (cost < best_cost) {
      best_cost = cost;
      best = len;
    }
  }
  return best;
}

CycleSearch find_cycle(const Motion& motion, const BodyLayout& body, const PoseTrack& track,
                       const CycleOptions& options) {
  CycleSearch out;
  const int n = motion.frame_count;
  out.end = n;
  const double fps = 1.0 / motion.frame_time_s;
  const int t_min = std::max(2, static_cast<int>(std::lround(options.min_period_s * fps)));
  const int t_max = std::min(static_cast<int>(std::lround(options.max_period_s * fps)), n / 2);
  if (t_max < t_min + 2) {
    out.reason = "too short for two cycles of at least " + std::to_string(t_min) + " frames";
    return out;
  }
  std::vector<char> steady = steady_frames(motion, body.body_root);
  std::vector<double> curve = period_curve(track, steady, t_min, t_max);
  if (std::none_of(curve.begin(), curve.end(), [](double d) { return std::isfinite(d); })) {
    steady.assign(n, 1);  // the steady part is too short: judge the whole clip
    curve = period_curve(track, steady, t_min, t_max);
  }
  const double d_min = *std::min_element(curve.begin(), curve.end());
  if (!std::isfinite(d_min)) {
    out.reason = "no period fits in the clip";
    return out;
  }
  // The shortest lag that is a local minimum nearly as good as the best one, so that twice
  // the period, which matches about as well (or better, when the period is not a whole
  // number of frames), is not taken for the period. Half the period swaps left and right and
  // matches badly, so it never qualifies.
  const double spread = steady_spread(track, steady);
  int best = -1;
  for (int i = 0; i < static_cast<int>(curve.size()); ++i) {
    const double left = i > 0 ? curve[i - 1] : kInf,
                 right = i + 1 < int(curve.size()) ? curve[i + 1] : kInf;
    if (curve[i] <= left && curve[i] <= right && curve[i] <= 1.2 * d_min + 0.05 * spread) {
      best = i;
      break;
    }
  }
  if (best < 0)
    best = static_cast<int>(std::min_element(curve.begin(), curve.end()) - curve.begin());
  double period = t_min + best;
  if (best > 0 && best + 1 < int(curve.size()) && std::isfinite(curve[best - 1]) &&
      std::isfinite(curve[best + 1])) {
    const double a = curve[best - 1], b = curve[best], c = curve[best + 1];
    const double denom = a - 2 * b + c;
    if (denom > 0) period += std::clamp(0.5 * (a - c) / denom, -0.5, 0.5);
  }
  out.period_frames = period;
  out.self_similarity = spread > 0 ? curve[best] / spread : 1.0;

  // Phase: left-foot-ahead maxima.
  const std::vector<double> g = gait_phase_signal(motion, body);
  bool feet_alternate = false;
  if (!g.empty()) {
    std::vector<double> gs;
    for (int f = 0; f < n; ++f)
      if (steady[f]) gs.push_back(g[f]);
    const double mid = percentile(gs, 0.5), high = percentile(gs, 0.95), low = percentile(gs, 0.05);
    const RigidTransform parent = parent_world_transform(motion, body.body_root);
    WorldPose pose0 = forward_kinematics(motion, 0);
    const double leg = std::abs(
        body_root_world(motion, body.body_root, parent, 0).translation.y() -
        0.5 * (pose0.positions[body.left_foot].y() + pose0.positions[body.right_foot].y()));
    feet_alternate = high - low >= options.min_stride_fraction * leg;
    const int half_window = std::max(1, static_cast<int>(period / 3));
    for (int f = 0; f < n && feet_alternate; ++f) {
      if (g[f] < mid + 0.3 * (high - mid)) continue;
      bool is_max = true;
      for (int k = std::max(0, f - half_window); k <= std::min(n - 1, f + half_window) && is_max;
           ++k)
        if (g[k] > g[f] || (g[k] == g[f] && k < f)) is_max = false;
      if (!is_max) continue;
      // A planted foot can hold the maximum for several frames: take the middle of the top.
      const double top = g[f] - 0.02 * (high - low);
      int a = f, b = f;
      while (a > 0 && g[a - 1] >= top) --a;
      while (b + 1 < n && g[b + 1] >= top) ++b;
      const int event = (a + b + 1) / 2;
      if (out.phase_events.empty() || event > out.phase_events.back())
        out.phase_events.push_back(event);
    }
  }

  out.cyclic = out.self_similarity <= options.max_self_similarity;
  if (!out.cyclic)
    out.reason = "not periodic (self-similarity " + std::to_string(out.self_similarity) + ")";
  if (out.cyclic && !g.empty() && (!feet_alternate || out.phase_events.size() < 2)) {
    out.cyclic = false;
    out.reason = "the feet do not alternate";
  }

  // The steady part's centre: prefer the cycle closest to it.
  double centre = 0;
  int steady_count = 0;
  for (int f = 0; f < n; ++f)
    if (steady[f]) {
      centre += f;
      ++steady_count;
    }
  centre = steady_count > 0 ? centre / steady_count : 0.5 * n;

  // Candidate cycles start at left-foot events. Prefer cycles away from the clip's first and
  // last 15 % (start/stop transients) and on steady frames; among those, the cycle that closes
  // its loop best (its pose returns closest to the start pose), ties broken towards the centre.
  auto score = [&](int begin, int len) {
    int unsteady = 0;
    for (int f = begin; f <= begin + len; ++f) unsteady += steady[f] ? 0 : 1;
    const bool interior = begin >= 0.15 * n && begin + len <= 0.85 * n;
    double closure = 0;
    for (int k = -1; k <= 1; ++k)
      if (begin + k >= 0 && begin + len + k < n)
        closure += pose_distance_sq(track, begin + k, track, begin + len + k);
    return (interior ? 0.0 : 1e9) + unsteady * 1e6 + closure / std::max(spread, 1e-12) +
           1e-6 * std::abs(begin + 0.5 * len - centre);
  };
  double best_score = kInf;
  for (int e : out.phase_events) {
    const int len = closing_cycle_length(track, e, period);
    if (len == 0) continue;
    const double s = score(e, len);
    if (s < best_score) {
      best_score = s;
      out.begin = e;
      out.end = e + len;
      out.phase_from_feet = true;
    }
  }
  if (!out.phase_from_feet) {
    // No foot events: the cycle starting nearest the centre of the steady part.
    const int len0 = static_cast<int>(std::lround(period));
    const int begin = std::clamp(static_cast<int>(std::lround(centre - 0.5 * len0)), 0,
                                 std::max(0, n - 1 - len0));
    const int len = closing_cycle_length(track, begin, period);
    if (len > 0) {
      out.begin = begin;
      out.end = begin + len;
    } else {
      out.cyclic = false;
      out.reason = "no complete cycle fits in the clip";
      out.begin = 0;
      out.end = n;
    }
  }
  return out;
}

}  // namespace manimo
