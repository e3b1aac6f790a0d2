// Which way in a space changes what: the gradient of a quantity over the space (arrows the
// plot draws) and the space's principal directions, the paper's H and V (grabs: the wrist
// moves left-right and up-down) and L and R (step-overs: each foot's clearance).
//
// Both come from the samples' measured quantities, not from extra syntheses: the gradient
// at a point is a least-squares plane through its nearest samples' values; the principal
// directions are the singular vectors of a least-squares linear map from the space's
// coordinates to the standardised quantity columns.
#pragma once
#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/control/space_quantities.h"

namespace manimo {

// The gradient of `values` (one per row of coords) at `point`: a plane fitted to the
// `neighbors` nearest samples, weighted toward the nearest. Zero when fewer than dims + 1
// samples have finite values.
Eigen::VectorXd quantity_gradient(const Eigen::MatrixXd& coords, const std::vector<double>& values,
                                  const Eigen::VectorXd& point, int neighbors = 12);

// The gradient on a grid x grid lattice over the first two axes' bounding box (rows: y
// outer, x inner). Requires coords with at least 2 columns.
struct GradientField {
  std::vector<Eigen::Vector2d> points, gradients;
};
GradientField gradient_field(const Eigen::MatrixXd& coords, const std::vector<double>& values,
                             int grid = 9, int neighbors = 12);

// One principal direction: a unit vector in the space and the quantity column it changes
// most (oriented so that column increases along it), with that column's change per unit
// of space distance.
struct SemanticDirection {
  Eigen::VectorXd direction;
  std::string quantity;  // a quantity_columns() name, e.g. "wrist_end.x"
  double change_per_unit = 0;
  double strength = 0;  // the singular value (standardised change per space unit)
};

// The min(dims, 2) strongest directions over the non-constant columns of `columns`
// (`only`: restrict to these column names; empty = all). Empty when no column varies.
std::vector<SemanticDirection> principal_directions(
    const Eigen::MatrixXd& coords, const std::vector<QuantityColumnValues>& columns,
    const std::vector<std::string>& only = {});

// `count` points evenly from `from` to `to` (both ends included; count 1: `from`).
std::vector<Eigen::VectorXd> strip_points(const Eigen::VectorXd& from, const Eigen::VectorXd& to,
                                          int count);

}  // namespace manimo
