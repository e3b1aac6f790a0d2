#include "ui/model/quantity_direction.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

namespace manimo::ui {

QuantityDirection quantity_direction(const std::vector<Vec2d>& positions,
                                     const std::vector<double>& values) {
  QuantityDirection out;
  const size_t n = std::min(positions.size(), values.size());
  // Centred sums for the 2 x 2 normal equations (numerically kinder than raw sums).
  double mu = 0, mv = 0, mq = 0;
  int count = 0;
  for (size_t i = 0; i < n; ++i)
    if (std::isfinite(values[i]) && std::isfinite(positions[i].x) && std::isfinite(positions[i].y))
      mu += positions[i].x, mv += positions[i].y, mq += values[i], ++count;
  if (count < 3) return out;
  mu /= count, mv /= count, mq /= count;
  Eigen::Matrix2d a = Eigen::Matrix2d::Zero();
  Eigen::Vector2d rhs = Eigen::Vector2d::Zero();
  double total = 0;
  for (size_t i = 0; i < n; ++i) {
    if (!(std::isfinite(values[i]) && std::isfinite(positions[i].x) &&
          std::isfinite(positions[i].y)))
      continue;
    const Eigen::Vector2d p(positions[i].x - mu, positions[i].y - mv);
    const double q = values[i] - mq;
    a += p * p.transpose();
    rhs += p * q;
    total += q * q;
  }
  if (total <= 0 || std::abs(a.determinant()) <= 1e-12 * std::pow(a.trace(), 2)) return out;
  const Eigen::Vector2d g = a.ldlt().solve(rhs);
  const double norm = g.norm();
  if (!(norm > 0) || !std::isfinite(norm)) return out;
  out.valid = true;
  out.dx = g.x() / norm, out.dy = g.y() / norm;
  out.per_unit = norm;
  out.explained = std::clamp(g.dot(rhs) / total, 0.0, 1.0);  // explained / total sum of squares
  return out;
}

std::string quantity_axis_label(const std::string& label, const std::string& quantity,
                                const QuantityDirection& d, bool vertical) {
  if (!d.valid || quantity.empty()) return label;
  const double along = vertical ? d.dy : d.dx;
  if (std::abs(along) < 0.82) return label;  // cos 35 degrees
  const char* way = vertical ? (along > 0 ? "up" : "down") : (along > 0 ? "->" : "<-");
  return label + "  (" + quantity + " grows " + way + ")";
}

}  // namespace manimo::ui
