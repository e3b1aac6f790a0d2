#include "core/prep/warp_fit.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

namespace manimo {

namespace {

// Euclidean projection of x onto {lo <= s_i <= hi, sum s_i = total}: s_i = clamp(x_i + mu).
Eigen::VectorXd project_steps(const Eigen::VectorXd& x, double lo, double hi, double total) {
  auto sum_at = [&](double mu) { return (x.array() + mu).cwiseMax(lo).cwiseMin(hi).sum(); };
  double a = lo - x.maxCoeff(), b = hi - x.minCoeff();  // sum_at(a) = n lo, sum_at(b) = n hi
  for (int it = 0; it < 100; ++it) {
    const double mid = 0.5 * (a + b);
    (sum_at(mid) < total ? a : b) = mid;
  }
  return (x.array() + 0.5 * (a + b)).cwiseMax(lo).cwiseMin(hi).matrix();
}

// H s = C^T C s + smoothness * D^T D s without forming C (cumulative sums) or D (differences).
struct FitHessian {
  int m;
  double smoothness;
  bool loop;
  Eigen::VectorXd operator*(const Eigen::VectorXd& s) const {
    Eigen::VectorXd out(m);
    // C s: w_i = sum of steps before i (i = 0..m); C^T w: out_k = sum_{i > k} w_i.
    double w = 0, tail = 0;
    Eigen::VectorXd prefix(m + 1);
    for (int i = 0; i <= m; ++i) prefix[i] = w, w += i < m ? s[i] : 0.0;
    for (int k = m - 1; k >= 0; --k) tail += prefix[k + 1], out[k] = tail;
    for (int i = 1; i < m; ++i) {
      const double e = smoothness * (s[i] - s[i - 1]);
      out[i] += e, out[i - 1] -= e;
    }
    if (loop) {
      const double e = smoothness * (s[0] - s[m - 1]);
      out[0] += e, out[m - 1] -= e;
    }
    return out;
  }
};

// The largest eigenvalue of H by power iteration (H is symmetric positive semi-definite),
// a little above it so the gradient step stays stable.
double largest_eigenvalue(const FitHessian& h) {
  Eigen::VectorXd v = Eigen::VectorXd::LinSpaced(h.m, 1.0, 2.0);
  double lambda = 0;
  for (int it = 0; it < 1000; ++it) {
    const Eigen::VectorXd hv = h * v;
    const double next = hv.norm() / v.norm();
    v = hv / hv.norm();
    if (std::abs(next - lambda) <= 1e-12 * next) {
      lambda = next;
      break;
    }
    lambda = next;
  }
  return lambda * (1 + 1e-6);
}

}  // namespace

std::vector<double> fit_smooth_warp(const std::vector<double>& alignment, const WarpFitOptions& o) {
  const int n = static_cast<int>(alignment.size());
  if (n < 3) return alignment;
  const double total = alignment.back() - alignment.front();
  const int m = n - 1;  // steps
  const double rate = total / m;
  if (!(rate > 0)) return alignment;
  const double lo = o.min_rate * rate, hi = o.max_rate * rate;

  // Past options.dense_frames, the same problem matrix-free: the dense form takes O(n^2)
  // memory and an O(n^3) eigen solve (10,000 frames: 2.4 GB and minutes).
  if (n > o.dense_frames) {
    const FitHessian h{m, o.smoothness, o.loop};
    Eigen::VectorXd g0(m);
    double tail = 0;
    for (int k = m - 1; k >= 0; --k) tail += alignment[k + 1] - alignment.front(), g0[k] = tail;
    const double lipschitz = largest_eigenvalue(h);
    Eigen::VectorXd s = project_steps(Eigen::VectorXd::Constant(m, rate), lo, hi, total);
    Eigen::VectorXd y = s;
    double t = 1;
    for (int it = 0; it < o.iterations; ++it) {
      const Eigen::VectorXd next = project_steps(y - (h * y - g0) / lipschitz, lo, hi, total);
      const double t_next = 0.5 * (1 + std::sqrt(1 + 4 * t * t));
      y = next + ((t - 1) / t_next) * (next - s);
      s = next;
      t = t_next;
    }
    std::vector<double> warp(n);
    warp[0] = alignment.front();
    for (int i = 1; i < n; ++i) warp[i] = warp[i - 1] + s(i - 1);
    warp.back() = alignment.back();
    return warp;
  }

  // w = a_0 + C s with C the cumulative sum (row i sums steps 0..i-1); data term over the
  // interior frames (the ends are fixed by the sum constraint).
  Eigen::MatrixXd c = Eigen::MatrixXd::Zero(n, m);
  for (int i = 1; i < n; ++i) c.row(i).head(i).setOnes();
  Eigen::VectorXd a(n);
  for (int i = 0; i < n; ++i) a(i) = alignment[i] - alignment.front();
  Eigen::MatrixXd d = Eigen::MatrixXd::Zero(o.loop ? m : m - 1, m);
  for (int i = 1; i < m; ++i) d(i - 1, i) = 1, d(i - 1, i - 1) = -1;
  if (o.loop) d(m - 1, 0) = 1, d(m - 1, m - 1) = -1;
  const Eigen::MatrixXd h = c.transpose() * c + o.smoothness * d.transpose() * d;
  const Eigen::VectorXd g0 = c.transpose() * a;
  const double lipschitz =
      Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(h).eigenvalues().maxCoeff();

  // FISTA on 1/2 s'Hs - g0's over the constraint set.
  Eigen::VectorXd s = project_steps(Eigen::VectorXd::Constant(m, rate), lo, hi, total);
  Eigen::VectorXd y = s;
  double t = 1;
  for (int it = 0; it < o.iterations; ++it) {
    const Eigen::VectorXd next = project_steps(y - (h * y - g0) / lipschitz, lo, hi, total);
    const double t_next = 0.5 * (1 + std::sqrt(1 + 4 * t * t));
    y = next + ((t - 1) / t_next) * (next - s);
    s = next;
    t = t_next;
  }
  std::vector<double> warp(n);
  warp[0] = alignment.front();
  for (int i = 1; i < n; ++i) warp[i] = warp[i - 1] + s(i - 1);
  warp.back() = alignment.back();
  return warp;
}

}  // namespace manimo
