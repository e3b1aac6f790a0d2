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

}  // namespace

std::vector<double> fit_smooth_warp(const std::vector<double>& alignment, const WarpFitOptions& o) {
  const int n = static_cast<int>(alignment.size());
  if (n < 3) return alignment;
  const double total = alignment.back() - alignment.front();
  const int m = n - 1;  // steps
  const double rate = total / m;
  if (!(rate > 0)) return alignment;
  const double lo = o.min_rate * rate, hi = o.max_rate * rate;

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
