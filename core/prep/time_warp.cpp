#include "core/prep/time_warp.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace manimo {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

// Step codes for backtracking.
enum Step : unsigned char { kNone, kDiag, kDiagThenClip, kDiagThenRef, kClip, kRef };

WarpPath backtrack(const std::vector<unsigned char>& step, int n, int m, double cost,
                   bool limited) {
  WarpPath path;
  path.cost = cost;
  path.slope_limited = limited;
  int i = n - 1, j = m - 1;
  path.pairs.push_back({i, j});
  while (i > 0 || j > 0) {
    switch (step[static_cast<size_t>(i) * m + j]) {
      case kDiag:
        --i, --j;
        break;
      case kDiagThenClip:  // from (i-1, j-2) via (i, j-1)
        path.pairs.push_back({i, j - 1});
        i -= 1, j -= 2;
        break;
      case kDiagThenRef:  // from (i-2, j-1) via (i-1, j)
        path.pairs.push_back({i - 1, j});
        i -= 2, j -= 1;
        break;
      case kClip:
        --j;
        break;
      case kRef:
        --i;
        break;
      default:
        i = 0, j = 0;
        break;  // unreachable for a valid table
    }
    path.pairs.push_back({i, j});
  }
  std::reverse(path.pairs.begin(), path.pairs.end());
  return path;
}
}  // namespace

WarpPath dtw_align(const Eigen::MatrixXd& d) {
  const int n = static_cast<int>(d.rows()), m = static_cast<int>(d.cols());
  std::vector<double> g(static_cast<size_t>(n) * m, kInf);
  std::vector<unsigned char> step(static_cast<size_t>(n) * m, kNone);
  auto at = [&](int i, int j) -> double& { return g[static_cast<size_t>(i) * m + j]; };
  auto get = [&](int i, int j) {
    return i < 0 || j < 0 ? kInf : g[static_cast<size_t>(i) * m + j];
  };
  const bool limited = (n - 1) <= 2 * (m - 1) && (m - 1) <= 2 * (n - 1);
  // A move leaves the diagonal only if it is cheaper by more than rounding: through held
  // poses every path costs the same, and the diagonal keeps the clip's own timing there.
  const double tie = 1e-9 * (d.size() > 0 ? d.cwiseAbs().maxCoeff() : 0.0);
  auto better = [tie](double c, double best) { return c < best - tie * (1.0 + std::abs(c)); };
  at(0, 0) = 2 * d(0, 0);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < m; ++j) {
      if (i == 0 && j == 0) continue;
      double best = kInf;
      unsigned char s = kNone;
      if (limited) {
        // Symmetric P = 1 (Sakoe & Chiba 1978): a horizontal or vertical move must follow a
        // diagonal one, so the local slope stays within [1/2, 2].
        const double diag = get(i - 1, j - 1) + 2 * d(i, j);
        if (diag < best) best = diag, s = kDiag;
        if (i >= 1 && j >= 2) {
          const double c = get(i - 1, j - 2) + 2 * d(i, j - 1) + d(i, j);
          if (better(c, best)) best = c, s = kDiagThenClip;
        }
        if (i >= 2 && j >= 1) {
          const double c = get(i - 2, j - 1) + 2 * d(i - 1, j) + d(i, j);
          if (better(c, best)) best = c, s = kDiagThenRef;
        }
      } else {
        const double diag = get(i - 1, j - 1) + 2 * d(i, j);
        if (diag < best) best = diag, s = kDiag;
        const double clip = get(i, j - 1) + d(i, j);
        if (better(clip, best)) best = clip, s = kClip;
        const double ref = get(i - 1, j) + d(i, j);
        if (better(ref, best)) best = ref, s = kRef;
      }
      at(i, j) = best;
      step[static_cast<size_t>(i) * m + j] = s;
    }
  return backtrack(step, n, m, at(n - 1, m - 1), limited);
}

std::vector<double> warp_from_path(const WarpPath& path, int reference_frames) {
  std::vector<double> sum(reference_frames, 0.0);
  std::vector<int> count(reference_frames, 0);
  for (const auto& [i, j] : path.pairs) {
    sum[i] += j;
    ++count[i];
  }
  std::vector<double> warp(reference_frames, 0.0);
  for (int i = 0; i < reference_frames; ++i)
    warp[i] = count[i] ? sum[i] / count[i] : (i ? warp[i - 1] : 0.0);
  // The ends are pinned to the path's ends (a mean would let the first frame drift to 0.5).
  if (!path.pairs.empty() && reference_frames > 0) {
    warp.front() = path.pairs.front().second;
    if (path.pairs.back().first == reference_frames - 1) warp.back() = path.pairs.back().second;
  }
  return warp;
}

double sample_warp(const std::vector<double>& warp, double u) {
  if (warp.empty()) return 0;
  const int n = static_cast<int>(warp.size());
  u = std::clamp(u, 0.0, double(n - 1));
  const int i0 = std::min(n - 1, static_cast<int>(std::floor(u)));
  const int i1 = std::min(n - 1, i0 + 1);
  const double t = u - i0;
  return (1 - t) * warp[i0] + t * warp[i1];
}

Motion resample_motion(const Motion& motion, const std::vector<double>& source_frames,
                       double frame_time_s) {
  Motion out = make_rest_motion(motion.shared_skeleton(), static_cast<int>(source_frames.size()),
                                frame_time_s);
  const int jc = motion.joint_count();
  const int last = motion.frame_count - 1;
  for (int k = 0; k < out.frame_count; ++k) {
    const double u = std::clamp(source_frames[k], 0.0, double(last));
    const int f0 = std::min(last, static_cast<int>(std::floor(u)));
    const int f1 = std::min(last, f0 + 1);
    const double t = u - f0;
    for (int j = 0; j < jc; ++j) {
      Eigen::Quaterniond q =
          t == 0 ? motion.rotation(f0, j) : motion.rotation(f0, j).slerp(t, motion.rotation(f1, j));
      q.normalize();
      out.rotation(k, j) = q;
      out.translation(k, j) = (1 - t) * motion.translation(f0, j) + t * motion.translation(f1, j);
    }
  }
  return out;
}

void make_hemisphere_consistent(Motion& motion, const std::vector<Eigen::Quaterniond>& references) {
  for (int f = 0; f < motion.frame_count; ++f)
    for (int j = 0; j < motion.joint_count(); ++j) {
      const Eigen::Quaterniond& r = f == 0 ? references[j] : motion.rotation(f - 1, j);
      Eigen::Quaterniond& q = motion.rotation(f, j);
      if (q.dot(r) < 0) q.coeffs() = -q.coeffs();
    }
}

}  // namespace manimo
