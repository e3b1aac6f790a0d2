// Which way the plot's colour quantity grows: the plane q = a + b u + c v fitted (least
// squares) to the plotted positions (u, v) of the points with a finite value. The plot
// draws the direction (b, c) as an arrow and names it on the axis it follows.
#pragma once
#include <string>
#include <vector>

#include "ui/model/plot_view.h"

namespace manimo::ui {

struct QuantityDirection {
  bool valid = false;     // enough points, and the quantity changes over the plot
  double dx = 0, dy = 0;  // unit, in plot coordinates (y up), pointing where q grows
  double per_unit = 0;    // |(b, c)|: the change of q per plot unit along (dx, dy)
  double explained = 0;   // R^2 of the plane: how much of q's variation it accounts for
};

// `values` has one entry per position (non-finite entries are left out). Not valid with
// fewer than 3 usable points, collinear positions, or a constant quantity.
QuantityDirection quantity_direction(const std::vector<Vec2d>& positions,
                                     const std::vector<double>& values);

// An axis label naming the direction when it runs along that axis (within about 35
// degrees): "horizontal: semantic axis 1  (wrist_end.x grows ->)", "vertical: ... (... grows
// up)". Otherwise the label alone.
std::string quantity_axis_label(const std::string& label, const std::string& quantity,
                                const QuantityDirection& d, bool vertical);

}  // namespace manimo::ui
