// The plot of a d-dimensional space: which two of its axes are shown, and the rule that
// turns a position on the plot back into a full space point. Plain functions on
// SpaceView, tested without ImGui. A view without full coordinates (SpaceView::coords
// empty) is the 2-D space of its points' (x, y), exactly as before d > 2 existed.
#pragma once
#include <string>
#include <vector>

#include "ui/model/engine.h"
#include "ui/model/plot_view.h"

namespace manimo::ui {

// The axes the plot shows, 0-based (the UI names them "axis 1".."axis d"). Valid for a
// d-dimensional space when both are in [0, d) and differ; d <= 2 always uses {0, 1}.
struct PlotAxes {
  int horizontal = 0, vertical = 1;
};
inline bool operator==(PlotAxes a, PlotAxes b) {
  return a.horizontal == b.horizontal && a.vertical == b.vertical;
}
inline bool operator!=(PlotAxes a, PlotAxes b) { return !(a == b); }

// The space's dimension: SpaceView::dims when coords holds dims values per point, else 2.
int space_dims(const SpaceView& space);
// Coordinate `axis` of point `point` (0 for an axis the space does not have).
double space_coordinate(const SpaceView& space, int point, int axis);
// The point's full coordinates (space_dims of them).
std::vector<double> space_point_coordinates(const SpaceView& space, int point);

// The horizontal / vertical axis selectors are shown for d >= 3 only.
bool plot_axes_selectable(const SpaceView& space);
// `axes` made valid for a d-dimensional space ({0, 1} when d <= 2 or when invalid).
PlotAxes plot_axes_valid(PlotAxes axes, int dims);
// Sets the horizontal (`vertical` false) or vertical axis to `axis`; choosing the axis
// the other selector shows swaps the two, so they stay distinct.
PlotAxes plot_axes_with(PlotAxes axes, bool vertical, int axis, int dims);
// "axis 1" .. "axis d".
std::string plot_axis_name(int axis);
// "(0.25, -1.5, 3)": each coordinate with `significant` digits (%g).
std::string coordinates_text(const std::vector<double>& point, int significant = 4);

// Every point's plotted position in the projection (for d <= 2: its (x, y)).
std::vector<Vec2d> plot_positions(const SpaceView& space, PlotAxes axes);
// A full point's plotted position; missing coordinates count as 0.
Vec2d plot_position_of(const std::vector<double>& point, PlotAxes axes);

// The sample nearest to `at` in the plotted projection (first of equals), -1 for none.
int plot_nearest_in_projection(const SpaceView& space, PlotAxes axes, Vec2d at);
// The full space point for plot position `at`: its plotted coordinates are `at`, and the
// hidden ones (d >= 3) are those of the sample nearest to `at` in the projection, so the
// point lies where the data is rather than at 0 on the unseen axes. d = 2: {x, y};
// d = 1: {x} (y is ignored); a view without coordinates: {x, y}.
std::vector<double> space_point_at(const SpaceView& space, PlotAxes axes, Vec2d at);

}  // namespace manimo::ui
