// The semantic-space plot's transform between space coordinates and screen pixels, with
// pan, zoom and fit-to-data, and hit-testing. Pure math: tested without ImGui.
// Space y points up; screen y points down. One scale for both axes (ISOMAP distances are
// isotropic, so a circle in the space stays a circle on screen).
#pragma once
#include <vector>

namespace manimo::ui {

struct Vec2d {
  double x = 0, y = 0;
};

// A screen rectangle in pixels: [x0, x1) x [y0, y1). Valid when x1 > x0 and y1 > y0.
struct ScreenRect {
  double x0 = 0, y0 = 0, x1 = 1, y1 = 1;
  double width() const { return x1 - x0; }
  double height() const { return y1 - y0; }
  bool contains(Vec2d p) const { return p.x >= x0 && p.x < x1 && p.y >= y0 && p.y < y1; }
};

// Which part of the space is shown: the space point at the rectangle's centre and the
// zoom. Valid when pixels_per_unit > 0.
struct PlotView {
  Vec2d center;
  double pixels_per_unit = 100;
};

Vec2d space_to_screen(const PlotView& view, const ScreenRect& rect, Vec2d space);
Vec2d screen_to_space(const PlotView& view, const ScreenRect& rect, Vec2d screen);

// Multiplies the zoom by `factor`, keeping the space point under `screen_anchor` fixed.
// The zoom is clamped to [1e-6, 1e9] pixels per unit so the transform stays invertible.
void plot_zoom_at(PlotView& view, const ScreenRect& rect, Vec2d screen_anchor, double factor);
// Moves the content by (dx, dy) pixels (as when dragging it).
void plot_pan_pixels(PlotView& view, double dx_px, double dy_px);
// The view that shows all `points` with `margin_px` to spare on each side; a default view
// around the origin when there are none, and a sensible zoom for a single point.
PlotView plot_fit(const std::vector<Vec2d>& points, const ScreenRect& rect, double margin_px = 24);

// The index of the point nearest to `screen` within `radius_px`, or -1.
int plot_hit_test(const std::vector<Vec2d>& points, const PlotView& view, const ScreenRect& rect,
                  Vec2d screen, double radius_px);

// The visible space range [x0,x1] x [y0,y1] (for axis labels).
struct SpaceRange {
  double x0 = 0, x1 = 0, y0 = 0, y1 = 0;
};
SpaceRange plot_visible_range(const PlotView& view, const ScreenRect& rect);

// "Nice" tick values (1, 2, 5 x 10^n steps) covering [lo, hi], about `target_count` of them.
std::vector<double> plot_ticks(double lo, double hi, int target_count = 6);

// Where a w x h legend goes inside `plot` (a margin from its edges): the corner that hides
// the least of `screen_points`, each counting its `weights` entry (1 when absent: a source
// clip can be made to count for many dense samples), top-left first on a tie.
ScreenRect plot_legend_rect(const std::vector<Vec2d>& screen_points, const ScreenRect& plot,
                            double w, double h, double margin_px = 6,
                            const std::vector<double>& weights = {});

}  // namespace manimo::ui
