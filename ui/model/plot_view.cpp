#include "ui/model/plot_view.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace manimo::ui {

namespace {
constexpr double kMinZoom = 1e-6, kMaxZoom = 1e9;
}

Vec2d space_to_screen(const PlotView& view, const ScreenRect& rect, Vec2d space) {
  const double cx = 0.5 * (rect.x0 + rect.x1), cy = 0.5 * (rect.y0 + rect.y1);
  return {cx + (space.x - view.center.x) * view.pixels_per_unit,
          cy - (space.y - view.center.y) * view.pixels_per_unit};
}

Vec2d screen_to_space(const PlotView& view, const ScreenRect& rect, Vec2d screen) {
  const double cx = 0.5 * (rect.x0 + rect.x1), cy = 0.5 * (rect.y0 + rect.y1);
  return {view.center.x + (screen.x - cx) / view.pixels_per_unit,
          view.center.y - (screen.y - cy) / view.pixels_per_unit};
}

void plot_zoom_at(PlotView& view, const ScreenRect& rect, Vec2d screen_anchor, double factor) {
  if (!(factor > 0) || !std::isfinite(factor)) return;
  const Vec2d anchor = screen_to_space(view, rect, screen_anchor);
  view.pixels_per_unit = std::clamp(view.pixels_per_unit * factor, kMinZoom, kMaxZoom);
  // Re-centre so that `anchor` maps back to `screen_anchor`.
  const Vec2d moved = space_to_screen(view, rect, anchor);
  plot_pan_pixels(view, screen_anchor.x - moved.x, screen_anchor.y - moved.y);
}

void plot_pan_pixels(PlotView& view, double dx_px, double dy_px) {
  view.center.x -= dx_px / view.pixels_per_unit;
  view.center.y += dy_px / view.pixels_per_unit;
}

PlotView plot_fit(const std::vector<Vec2d>& points, const ScreenRect& rect, double margin_px) {
  PlotView view;
  double x0 = std::numeric_limits<double>::infinity(), x1 = -x0, y0 = x0, y1 = -x0;
  for (const Vec2d& p : points) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) continue;
    x0 = std::min(x0, p.x), x1 = std::max(x1, p.x);
    y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
  }
  if (!(x1 >= x0)) return view;  // no finite points: the default view
  view.center = {0.5 * (x0 + x1), 0.5 * (y0 + y1)};
  const double w = std::max(1.0, rect.width() - 2 * margin_px);
  const double h = std::max(1.0, rect.height() - 2 * margin_px);
  const double span_x = x1 - x0, span_y = y1 - y0;
  if (span_x <= 0 && span_y <= 0) {
    view.pixels_per_unit = std::min(w, h);  // one point (or all equal): one unit across
  } else {
    const double sx = span_x > 0 ? w / span_x : kMaxZoom;
    const double sy = span_y > 0 ? h / span_y : kMaxZoom;
    view.pixels_per_unit = std::clamp(std::min(sx, sy), kMinZoom, kMaxZoom);
  }
  return view;
}

int plot_hit_test(const std::vector<Vec2d>& points, const PlotView& view, const ScreenRect& rect,
                  Vec2d screen, double radius_px) {
  int best = -1;
  double best_d2 = radius_px * radius_px;
  for (size_t i = 0; i < points.size(); ++i) {
    const Vec2d s = space_to_screen(view, rect, points[i]);
    const double d2 = (s.x - screen.x) * (s.x - screen.x) + (s.y - screen.y) * (s.y - screen.y);
    if (d2 <= best_d2) best_d2 = d2, best = static_cast<int>(i);
  }
  return best;
}

SpaceRange plot_visible_range(const PlotView& view, const ScreenRect& rect) {
  const Vec2d a = screen_to_space(view, rect, {rect.x0, rect.y1});
  const Vec2d b = screen_to_space(view, rect, {rect.x1, rect.y0});
  return {a.x, b.x, a.y, b.y};
}

std::vector<double> plot_ticks(double lo, double hi, int target_count) {
  std::vector<double> ticks;
  if (!(hi > lo) || !std::isfinite(lo) || !std::isfinite(hi) || target_count < 1) return ticks;
  const double raw = (hi - lo) / target_count;
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  double step = magnitude;
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * magnitude >= raw) {
      step = m * magnitude;
      break;
    }
  // Far from the origin (zoomed out, panned far, zoomed in) the step can be below the
  // spacing of doubles there: `t += step` would stop moving. An integer index with a cap
  // always ends; steps that do not move `lo` have no distinct ticks to show.
  const double first = std::ceil(lo / step) * step;
  if (!std::isfinite(step) || !std::isfinite(first) || lo + step == lo || first + step == first)
    return ticks;
  const int cap = 4 * target_count + 2;  // a 1-2-5 step gives at most target_count + 1
  for (int i = 0; i < cap; ++i) {
    const double t = first + i * step;
    if (t > hi + step * 1e-9) break;
    ticks.push_back(std::abs(t) < step * 1e-9 ? 0.0 : t);
  }
  return ticks;
}

ScreenRect plot_legend_rect(const std::vector<Vec2d>& screen_points, const ScreenRect& plot,
                            double w, double h, double margin_px,
                            const std::vector<double>& weights) {
  const double left = plot.x0 + margin_px, right = plot.x1 - margin_px - w;
  // Below the top edge's axis label, above the bottom edge's tick labels.
  const double top = plot.y0 + margin_px + 16, bottom = plot.y1 - margin_px - h - 32;
  const Vec2d corners[4] = {{left, top}, {left, bottom}, {right, top}, {right, bottom}};
  ScreenRect best{left, top, left + w, top + h};
  double best_covered = -1;
  for (const Vec2d& c : corners) {
    const ScreenRect r{c.x, c.y, c.x + w, c.y + h};
    double covered = 0;
    for (size_t i = 0; i < screen_points.size(); ++i)
      if (r.contains(screen_points[i])) covered += i < weights.size() ? weights[i] : 1.0;
    if (best_covered < 0 || covered < best_covered) best = r, best_covered = covered;
  }
  return best;
}

}  // namespace manimo::ui
