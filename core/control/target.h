// A target for one quantity (core/control/quantities.h), as `--target NAME=V[,V,V]` gives
// it, and how far a measured motion is from it.
#pragma once
#include <string>
#include <vector>

#include "core/base/result.h"
#include "core/control/quantities.h"

namespace manimo {

// Valid when value has quantity_info(id).size finite components, or one when `component`
// picks a single component of a 3-vector quantity ("wrist_end.y=120": a height alone).
struct QuantityTarget {
  QuantityId id = QuantityId::wrist_peak;
  std::vector<double> value;
  int component = -1;  // -1: all components; 0, 1, 2: x, y or z alone
};

// "wrist_peak=10,120,40", "wrist_end.y=120", "root_speed=120". Errors name the text and say
// what is expected.
Result<QuantityTarget> parse_quantity_target(const std::string& text);

// "wrist_peak=10,120,40" (the inverse of parse_quantity_target, for logs).
std::string format_quantity_target(const QuantityTarget& target);

// How well one target is met.
struct TargetError {
  QuantityTarget target;
  std::vector<double> achieved;
  double error = 0;      // Euclidean distance in the quantity's unit; +inf when unmeasurable
  double tolerance = 0;  // the error within which the target counts as reached
  bool reached() const { return error <= tolerance; }
};

TargetError target_error(const QuantityTarget& target, const MotionQuantities& achieved);

// The solver's objective: the sum over targets of (error / tolerance)^2, so targets in
// different units weigh alike and a value below 1 per target means "reached".
double target_cost(const std::vector<QuantityTarget>& targets, const MotionQuantities& achieved);

// The quantities `targets` need measured.
QuantityMask target_mask(const std::vector<QuantityTarget>& targets);

}  // namespace manimo
