#include "core/control/semantic_directions.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "core/space/synthesis.h"

namespace manimo {

namespace {
// argmin |a x - b| through the normal equations (a has a few columns), with an SVD so a
// degenerate neighbourhood (samples on a line) gives the minimum-norm answer, not NaN.
Eigen::MatrixXd least_squares(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  const Eigen::JacobiSVD<Eigen::MatrixXd, Eigen::NoQRPreconditioner> svd(
      a.transpose() * a, Eigen::ComputeFullU | Eigen::ComputeFullV);
  return svd.solve(a.transpose() * b);
}
}  // namespace

Eigen::VectorXd quantity_gradient(const Eigen::MatrixXd& coords, const std::vector<double>& values,
                                  const Eigen::VectorXd& point, int neighbors) {
  const int d = static_cast<int>(coords.cols());
  std::vector<int> idx;
  std::vector<double> dist;
  nearest_samples(coords, point, std::min<int>(neighbors, static_cast<int>(coords.rows())), idx,
                  dist);
  std::vector<int> rows;
  for (int i : idx)
    if (std::isfinite(values[i])) rows.push_back(i);
  if (static_cast<int>(rows.size()) < d + 1) return Eigen::VectorXd::Zero(d);
  // Weights fall off over the neighbourhood's radius, so the plane is local but not
  // dominated by the single nearest sample.
  const double radius = std::max(dist.back(), 1e-12);
  Eigen::MatrixXd a(rows.size(), d + 1);
  Eigen::VectorXd b(rows.size());
  for (size_t r = 0; r < rows.size(); ++r) {
    const double w = 1.0 / (1.0 + (coords.row(rows[r]).transpose() - point).norm() / radius);
    a.row(r) << w, w * (coords.row(rows[r]) - point.transpose());
    b(r) = w * values[rows[r]];
  }
  const Eigen::VectorXd x = least_squares(a, b);
  return x.tail(d);
}

GradientField gradient_field(const Eigen::MatrixXd& coords, const std::vector<double>& values,
                             int grid, int neighbors) {
  GradientField f;
  if (coords.cols() < 2 || coords.rows() == 0 || grid < 2) return f;
  const Eigen::VectorXd lo = coords.colwise().minCoeff().transpose();
  const Eigen::VectorXd hi = coords.colwise().maxCoeff().transpose();
  Eigen::VectorXd p = 0.5 * (lo + hi);
  for (int gy = 0; gy < grid; ++gy)
    for (int gx = 0; gx < grid; ++gx) {
      p(0) = lo(0) + (hi(0) - lo(0)) * gx / (grid - 1);
      p(1) = lo(1) + (hi(1) - lo(1)) * gy / (grid - 1);
      const Eigen::VectorXd g = quantity_gradient(coords, values, p, neighbors);
      f.points.emplace_back(p(0), p(1));
      f.gradients.emplace_back(g(0), g(1));
    }
  return f;
}

std::vector<SemanticDirection> principal_directions(
    const Eigen::MatrixXd& coords, const std::vector<QuantityColumnValues>& columns,
    const std::vector<std::string>& only) {
  std::vector<SemanticDirection> out;
  const int n = static_cast<int>(coords.rows()), d = static_cast<int>(coords.cols());
  std::vector<const QuantityColumnValues*> used;
  for (const QuantityColumnValues& c : columns) {
    if (c.constant || static_cast<int>(c.values.size()) != n) continue;
    if (!only.empty() && std::find(only.begin(), only.end(), c.name) == only.end()) continue;
    if (std::all_of(c.values.begin(), c.values.end(), [](double v) { return std::isfinite(v); }))
      used.push_back(&c);
  }
  if (used.empty() || n < d + 1) return out;
  // Least squares: values ~ intercept + coords * slope, per standardised column.
  Eigen::MatrixXd a(n, d + 1);
  a.col(0).setOnes();
  a.rightCols(d) = coords;
  Eigen::MatrixXd b(n, used.size());
  std::vector<double> scale(used.size());
  for (size_t c = 0; c < used.size(); ++c) {
    const Eigen::Map<const Eigen::VectorXd> v(used[c]->values.data(), n);
    const double mean = v.mean();
    scale[c] = std::sqrt((v.array() - mean).square().mean());
    b.col(c) = (v.array() - mean) / std::max(scale[c], 1e-12);
  }
  const Eigen::MatrixXd slope = least_squares(a, b).bottomRows(d);  // d x C
  // slope^T maps a space step to standardised column changes. Its right singular vectors
  // (the eigenvectors of slope slope^T, strongest first) are the space directions; slope^T v
  // is the column mix each changes.
  const Eigen::JacobiSVD<Eigen::MatrixXd, Eigen::NoQRPreconditioner> eig(
      slope * slope.transpose(), Eigen::ComputeFullU | Eigen::ComputeFullV);
  const int count = std::min(d, 2);
  for (int e = 0; e < count; ++e) {  // singular values descend
    const double strength = std::sqrt(std::max(0.0, eig.singularValues()(e)));
    if (strength <= 1e-12) break;
    const Eigen::VectorXd mix = slope.transpose() * eig.matrixV().col(e);
    SemanticDirection s;
    s.direction = eig.matrixV().col(e);
    s.strength = strength;
    // Label by the column this direction changes most that no stronger direction claimed.
    int best = -1;
    for (int c = 0; c < static_cast<int>(used.size()); ++c) {
      const bool taken = std::any_of(out.begin(), out.end(), [&](const SemanticDirection& o) {
        return o.quantity == used[c]->name;
      });
      if (!taken && (best < 0 || std::abs(mix(c)) > std::abs(mix(best)))) best = c;
    }
    if (best < 0) break;
    const double change = (slope.transpose().row(best) * s.direction)(0) * scale[best];
    if (change < 0) s.direction = -s.direction;
    s.quantity = used[best]->name;
    s.change_per_unit = std::abs(change);
    out.push_back(std::move(s));
  }
  return out;
}

std::vector<Eigen::VectorXd> strip_points(const Eigen::VectorXd& from, const Eigen::VectorXd& to,
                                          int count) {
  std::vector<Eigen::VectorXd> p;
  for (int i = 0; i < count; ++i)
    p.push_back(count == 1 ? from
                           : Eigen::VectorXd(from + (to - from) * (double(i) / (count - 1))));
  return p;
}

}  // namespace manimo
