// What the plot draws for physical control: the colour quantity's gradient arrows, the
// space's two principal directions labelled with what they change (the paper's H/V, L/R),
// and the point solved for the wrist target.
#include "ui/panels/plot_overlays.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace manimo::ui {

namespace {

ImVec2 im(Vec2d p) { return ImVec2(static_cast<float>(p.x), static_cast<float>(p.y)); }

void arrow(ImDrawList* dl, ImVec2 from, ImVec2 to, unsigned colour, float thickness) {
  dl->AddLine(from, to, colour, thickness);
  const float dx = to.x - from.x, dy = to.y - from.y;
  const float len = std::sqrt(dx * dx + dy * dy);
  if (len < 1) return;
  const float ux = dx / len, uy = dy / len, head = std::min(7.0f, 0.4f * len);
  dl->AddTriangleFilled(to, ImVec2(to.x - head * (ux - 0.5f * uy), to.y - head * (uy + 0.5f * ux)),
                        ImVec2(to.x - head * (ux + 0.5f * uy), to.y - head * (uy - 0.5f * ux)),
                        colour);
}

}  // namespace

void draw_control_overlays(ImDrawList* dl, const SpaceView& s, const PlotState& plot,
                           const ScreenRect& rect, const TargetState& target) {
  const bool planar = s.dims <= 2;  // arrows and directions live on the first two axes
  if (plot.show_directions && planar && plot.color_mode == ColorMode::Quantity &&
      plot.quantity >= 0 && plot.quantity < static_cast<int>(s.quantities.size())) {
    const QuantityColumn& q = s.quantities[plot.quantity];
    double longest = 0;
    for (const auto& a : q.arrows) longest = std::max(longest, std::hypot(a[2], a[3]));
    if (longest > 0)
      for (const auto& a : q.arrows) {
        const double len = std::hypot(a[2], a[3]) / longest;  // screen y points down
        const Vec2d from = space_to_screen(plot.view, rect, {a[0], a[1]});
        const double g = std::hypot(a[2], a[3]);
        if (g <= 0) continue;
        const Vec2d to{from.x + 22 * len * a[2] / g, from.y - 22 * len * a[3] / g};
        arrow(dl, im(from), im(to), IM_COL32(255, 255, 255, 150), 1.2f);
      }
  }
  if (plot.show_directions && planar && !s.directions.empty() && !s.points.empty()) {
    double x0 = s.points[0].x, x1 = x0, y0 = s.points[0].y, y1 = y0;
    for (const PlotPoint& p : s.points)
      x0 = std::min(x0, p.x), x1 = std::max(x1, p.x), y0 = std::min(y0, p.y),
      y1 = std::max(y1, p.y);
    const Vec2d centre = space_to_screen(plot.view, rect, {0.5 * (x0 + x1), 0.5 * (y0 + y1)});
    const char* names[] = {"1", "2"};
    for (size_t i = 0; i < s.directions.size() && i < 2; ++i) {
      const SemanticAxis& d = s.directions[i];
      const ImVec2 to(static_cast<float>(centre.x + 70 * d.dx),
                      static_cast<float>(centre.y - 70 * d.dy));
      const unsigned c = i == 0 ? IM_COL32(255, 220, 90, 255) : IM_COL32(120, 220, 255, 255);
      arrow(dl, im(centre), to, c, 2.5f);
      const std::string label = std::string(names[i]) + ": +" + d.quantity;
      dl->AddText(ImVec2(to.x + 4, to.y - 7), c, label.c_str());
    }
  }
  if (target.enabled && target.solved && target.point.size() >= 2 && planar) {
    const ImVec2 p = im(space_to_screen(plot.view, rect, {target.point[0], target.point[1]}));
    const unsigned c = target.outside ? IM_COL32(255, 140, 60, 255) : IM_COL32(255, 240, 80, 255);
    dl->AddCircle(p, 11, c, 20, 2);
    dl->AddLine(ImVec2(p.x - 15, p.y), ImVec2(p.x - 6, p.y), c, 2);
    dl->AddLine(ImVec2(p.x + 6, p.y), ImVec2(p.x + 15, p.y), c, 2);
    dl->AddLine(ImVec2(p.x, p.y - 15), ImVec2(p.x, p.y - 6), c, 2);
    dl->AddLine(ImVec2(p.x, p.y + 6), ImVec2(p.x, p.y + 15), c, 2);
  }
}

}  // namespace manimo::ui
