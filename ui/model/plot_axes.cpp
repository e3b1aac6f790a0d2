#include "ui/model/plot_axes.h"

#include <cstdio>
#include <limits>

namespace manimo::ui {

int space_dims(const SpaceView& space) {
  if (space.dims >= 1 && space.coords.size() == space.points.size() * space.dims) return space.dims;
  return 2;
}

double space_coordinate(const SpaceView& space, int point, int axis) {
  if (point < 0 || point >= static_cast<int>(space.points.size()) || axis < 0) return 0;
  const int d = space_dims(space);
  if (axis >= d) return 0;
  if (space.coords.empty()) return axis == 0 ? space.points[point].x : space.points[point].y;
  return space.coords[static_cast<size_t>(point) * d + axis];
}

std::vector<double> space_point_coordinates(const SpaceView& space, int point) {
  std::vector<double> out;
  for (int a = 0; a < space_dims(space); ++a) out.push_back(space_coordinate(space, point, a));
  return out;
}

bool plot_axes_selectable(const SpaceView& space) { return space_dims(space) >= 3; }

PlotAxes plot_axes_valid(PlotAxes axes, int dims) {
  if (dims <= 2) return {};
  const bool in_range =
      axes.horizontal >= 0 && axes.horizontal < dims && axes.vertical >= 0 && axes.vertical < dims;
  if (!in_range || axes.horizontal == axes.vertical) return {};
  return axes;
}

PlotAxes plot_axes_with(PlotAxes axes, bool vertical, int axis, int dims) {
  axes = plot_axes_valid(axes, dims);
  if (dims <= 2 || axis < 0 || axis >= dims) return axes;
  int& mine = vertical ? axes.vertical : axes.horizontal;
  int& other = vertical ? axes.horizontal : axes.vertical;
  if (axis == other) other = mine;
  mine = axis;
  return axes;
}

std::string plot_axis_name(int axis) { return "axis " + std::to_string(axis + 1); }

std::string coordinates_text(const std::vector<double>& point, int significant) {
  std::string out = "(";
  char buf[64];
  for (size_t i = 0; i < point.size(); ++i) {
    std::snprintf(buf, sizeof buf, "%.*g", significant, point[i]);
    out += (i ? ", " : "") + std::string(buf);
  }
  return out + ")";
}

std::vector<Vec2d> plot_positions(const SpaceView& space, PlotAxes axes) {
  std::vector<Vec2d> out;
  out.reserve(space.points.size());
  if (space_dims(space) <= 2) {
    for (const PlotPoint& p : space.points) out.push_back({p.x, p.y});
    return out;
  }
  axes = plot_axes_valid(axes, space_dims(space));
  for (int i = 0; i < static_cast<int>(space.points.size()); ++i)
    out.push_back(
        {space_coordinate(space, i, axes.horizontal), space_coordinate(space, i, axes.vertical)});
  return out;
}

Vec2d plot_position_of(const std::vector<double>& point, PlotAxes axes) {
  auto at = [&](int a) { return a >= 0 && a < static_cast<int>(point.size()) ? point[a] : 0.0; };
  return {at(axes.horizontal), at(axes.vertical)};
}

int plot_nearest_in_projection(const SpaceView& space, PlotAxes axes, Vec2d at) {
  const std::vector<Vec2d> pts = plot_positions(space, axes);
  int best = -1;
  double best_d2 = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < pts.size(); ++i) {
    const double dx = pts[i].x - at.x, dy = pts[i].y - at.y;
    const double d2 = dx * dx + dy * dy;
    if (d2 < best_d2) best_d2 = d2, best = static_cast<int>(i);
  }
  return best;
}

std::vector<double> space_point_at(const SpaceView& space, PlotAxes axes, Vec2d at) {
  const int d = space_dims(space);
  if (d == 1) return {at.x};
  if (d == 2) return {at.x, at.y};
  axes = plot_axes_valid(axes, d);
  std::vector<double> point(d, 0.0);
  const int nearest = plot_nearest_in_projection(space, axes, at);
  if (nearest >= 0) point = space_point_coordinates(space, nearest);
  point[axes.horizontal] = at.x;
  point[axes.vertical] = at.y;
  return point;
}

}  // namespace manimo::ui
