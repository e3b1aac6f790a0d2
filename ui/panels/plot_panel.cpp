#include "ui/panels/plot_panel.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "ui/actions/editor_actions.h"
#include "ui/panels/plot_overlays.h"

namespace manimo::ui {

namespace {
ImVec2 to_im(Vec2d v) { return ImVec2(static_cast<float>(v.x), static_cast<float>(v.y)); }
Vec2d from_im(ImVec2 v) { return {v.x, v.y}; }

// The quantity column's finite range.
void quantity_range(const QuantityColumn& q, double& lo, double& hi) {
  lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (double v : q.values)
    if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
  if (!(hi >= lo)) lo = 0, hi = 1;
}

unsigned point_colour(const SpaceView& s, const PlotState& plot, int i, double q_lo, double q_hi) {
  const PlotPoint& p = s.points[i];
  switch (plot.color_mode) {
    case ColorMode::Kind:
      return p.kind == PointKind::SourceClip ? IM_COL32(255, 200, 60, 255)
                                             : IM_COL32(120, 170, 255, 255);
    case ColorMode::Label:
      return p.label >= 0 ? label_colour(p.label) : IM_COL32(170, 170, 170, 255);
    case ColorMode::Quantity: {
      if (plot.quantity < 0 || plot.quantity >= static_cast<int>(s.quantities.size())) break;
      const double v = s.quantities[plot.quantity].values[i];
      if (!std::isfinite(v)) return IM_COL32(90, 90, 90, 255);
      return ramp_colour(q_hi > q_lo ? (v - q_lo) / (q_hi - q_lo) : 0.5);
    }
  }
  return IM_COL32(170, 170, 170, 255);
}

unsigned with_alpha(unsigned c, int a) {
  return (c & ~IM_COL32_A_MASK) | (static_cast<unsigned>(a) << IM_COL32_A_SHIFT);
}

void draw_axes(ImDrawList* dl, const PlotView& view, const ScreenRect& r,
               const std::string& x_label, const std::string& y_label) {
  const SpaceRange range = plot_visible_range(view, r);
  const ImU32 grid = IM_COL32(255, 255, 255, 22), text = IM_COL32(200, 200, 200, 160);
  char buf[128];
  for (double t : plot_ticks(range.x0, range.x1, 6)) {
    const float x = static_cast<float>(space_to_screen(view, r, {t, 0}).x);
    dl->AddLine(ImVec2(x, static_cast<float>(r.y0)), ImVec2(x, static_cast<float>(r.y1)), grid);
    std::snprintf(buf, sizeof buf, "%g", t);
    dl->AddText(ImVec2(x + 2, static_cast<float>(r.y1) - 16), text, buf);
  }
  for (double t : plot_ticks(range.y0, range.y1, 5)) {
    const float y = static_cast<float>(space_to_screen(view, r, {0, t}).y);
    dl->AddLine(ImVec2(static_cast<float>(r.x0), y), ImVec2(static_cast<float>(r.x1), y), grid);
    std::snprintf(buf, sizeof buf, "%g", t);
    // On the right edge, clear of the axis labels in its top and bottom corners.
    if (y - 14 > r.y0 + 20 && y < r.y1 - 36)
      dl->AddText(ImVec2(static_cast<float>(r.x1) - ImGui::CalcTextSize(buf).x - 4, y - 14), text,
                  buf);
  }
  // What the axes are: ISOMAP's coordinates have no unit, they are the space's own axes.
  const ImU32 label = IM_COL32(225, 225, 225, 210);
  ImVec2 sz = ImGui::CalcTextSize(x_label.c_str());
  dl->AddText(ImVec2(static_cast<float>(r.x1) - sz.x - 6, static_cast<float>(r.y1) - 32), label,
              x_label.c_str());
  sz = ImGui::CalcTextSize(y_label.c_str());
  dl->AddText(ImVec2(static_cast<float>(r.x1) - sz.x - 6, static_cast<float>(r.y0) + 4), label,
              y_label.c_str());
}

void draw_legend(ImDrawList* dl, const SpaceView& s, const PlotState& plot, const ScreenRect& r,
                 const std::vector<Vec2d>& screen_points, const std::vector<double>& weights,
                 double q_lo, double q_hi) {
  // A translucent backing so points under the legend do not hide its text.
  int rows = 2;
  float width = 110;
  if (plot.color_mode == ColorMode::Label) {
    rows += static_cast<int>(std::min<size_t>(s.labels.size(), 12));
    for (size_t i = 0; i < s.labels.size() && i < 12; ++i)
      width = std::max(width, 22 + ImGui::CalcTextSize(s.labels[i].c_str()).x);
  } else if (plot.color_mode == ColorMode::Quantity && plot.quantity >= 0 &&
             plot.quantity < static_cast<int>(s.quantities.size())) {
    rows += plot.quantity_direction.valid ? 4 : 3;
    width = std::max(130.0f, 8 + ImGui::CalcTextSize(s.quantities[plot.quantity].name.c_str()).x);
  }
  // In the corner where it hides the fewest points.
  const ScreenRect box =
      plot_legend_rect(screen_points, r, width + 8, rows * 16.0f + 5, 6, weights);
  const float x = static_cast<float>(box.x0) + 4;
  float y = static_cast<float>(box.y0) + 3;
  dl->AddRectFilled(ImVec2(static_cast<float>(box.x0), static_cast<float>(box.y0)),
                    ImVec2(static_cast<float>(box.x1), static_cast<float>(box.y1)),
                    IM_COL32(20, 22, 26, 190), 4);
  const ImU32 text = IM_COL32(230, 230, 230, 230);
  auto entry = [&](ImU32 col, const char* label, float radius) {
    dl->AddCircleFilled(ImVec2(x + 5, y + 7), radius, col, 12);
    dl->AddText(ImVec2(x + 16, y), text, label);
    y += 16;
  };
  entry(IM_COL32(230, 230, 230, 255), "source clip", 5);
  entry(IM_COL32(230, 230, 230, 150), "dense sample", 2);
  if (plot.color_mode == ColorMode::Kind) return;
  if (plot.color_mode == ColorMode::Label) {
    for (size_t i = 0; i < s.labels.size() && i < 12; ++i)
      entry(label_colour(static_cast<int>(i)), s.labels[i].c_str(), 5);
    return;
  }
  if (plot.quantity < 0 || plot.quantity >= static_cast<int>(s.quantities.size())) return;
  dl->AddText(ImVec2(x, y), text, s.quantities[plot.quantity].name.c_str());
  y += 16;
  for (int i = 0; i < 60; ++i)
    dl->AddRectFilled(ImVec2(x + i * 2.0f, y), ImVec2(x + i * 2.0f + 2, y + 8),
                      ramp_colour(i / 59.0));
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.3g", q_lo);
  dl->AddText(ImVec2(x, y + 10), text, buf);
  std::snprintf(buf, sizeof buf, "%.3g", q_hi);
  dl->AddText(ImVec2(x + 120 - ImGui::CalcTextSize(buf).x, y + 10), text, buf);
  // Which way it grows on the plot (screen y points down).
  const QuantityDirection& d = plot.quantity_direction;
  if (!d.valid) return;
  y += 28;
  const ImVec2 c(x + 8, y + 7);
  const float ux = static_cast<float>(d.dx), uy = static_cast<float>(-d.dy);
  const ImVec2 tip(c.x + 7 * ux, c.y + 7 * uy);
  const ImU32 col = IM_COL32(255, 230, 120, 255);
  dl->AddLine(ImVec2(c.x - 7 * ux, c.y - 7 * uy), tip, col, 2);
  dl->AddTriangleFilled(tip, ImVec2(tip.x - 5 * (ux - 0.6f * uy), tip.y - 5 * (uy + 0.6f * ux)),
                        ImVec2(tip.x - 5 * (ux + 0.6f * uy), tip.y - 5 * (uy - 0.6f * ux)), col);
  dl->AddText(ImVec2(x + 22, y), text, "grows this way");
}
}  // namespace

unsigned label_colour(int label) {
  static const ImU32 palette[] = {IM_COL32(255, 120, 90, 255),  IM_COL32(90, 200, 120, 255),
                                  IM_COL32(100, 150, 255, 255), IM_COL32(240, 200, 60, 255),
                                  IM_COL32(200, 110, 230, 255), IM_COL32(80, 210, 220, 255),
                                  IM_COL32(250, 150, 200, 255), IM_COL32(160, 200, 80, 255)};
  return palette[static_cast<unsigned>(label) % (sizeof palette / sizeof palette[0])];
}

unsigned ramp_colour(double t) {
  // A perceptual blue -> teal -> yellow ramp (viridis-like) in three linear pieces.
  t = std::clamp(std::isfinite(t) ? t : 0.0, 0.0, 1.0);
  const double stops[4][3] = {{68, 1, 84}, {59, 82, 139}, {33, 145, 140}, {253, 231, 37}};
  const double f = t * 3;
  const int i = std::min(2, static_cast<int>(f));
  const double u = f - i;
  auto mix = [&](int c) {
    return static_cast<int>(stops[i][c] + (stops[i + 1][c] - stops[i][c]) * u);
  };
  return IM_COL32(mix(0), mix(1), mix(2), 255);
}

void plot_panel(EditorState& state, const Engine& engine) {
  LoadedSpace* space = active_space(state);
  ImVec2 origin = ImGui::GetCursorScreenPos();
  ImVec2 size = ImGui::GetContentRegionAvail();
  size.x = std::max(size.x, 64.0f), size.y = std::max(size.y, 64.0f);
  ImGui::InvisibleButton("plot_canvas", size,
                         ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight |
                             ImGuiButtonFlags_MouseButtonMiddle);
  const bool hovered = ImGui::IsItemHovered();
  const bool active = ImGui::IsItemActive();
  const ImGuiIO& io = ImGui::GetIO();
  const ScreenRect rect{origin.x, origin.y, origin.x + size.x, origin.y + size.y};
  ImDrawList* dl = ImGui::GetWindowDrawList();
  dl->AddRectFilled(origin, ImVec2(origin.x + size.x, origin.y + size.y),
                    IM_COL32(28, 30, 36, 255));
  dl->AddRect(origin, ImVec2(origin.x + size.x, origin.y + size.y), IM_COL32(255, 255, 255, 50));
  // Clicking the canvas focuses it; the arrows nudge the point while it is hovered or focused.
  state.plot_focused = hovered || ImGui::IsItemFocused();
  if (!space) {
    dl->AddText(ImVec2(origin.x + 12, origin.y + 12), IM_COL32(220, 220, 220, 255),
                "No space loaded. Open a space file (Ctrl+O) or add BVH clips and build one.");
    return;
  }
  SpaceView& s = space->view;
  PlotState& plot = space->plot;
  plot.last_rect = rect;
  const int dims = space_dims(s);
  plot.axes = plot_axes_valid(plot.axes, dims);
  // The chosen projection: plotting, hit testing, Fit, pins and clicks all use it.
  const std::vector<Vec2d> pts = plot_positions(s, plot.axes);
  if (!plot.fitted) {
    plot.view = plot_fit(pts, rect, 28);
    plot.fitted = true;
  }
  const Vec2d mouse = from_im(io.MousePos);

  // --- Input. Zoom and pan first, so a click this frame maps through the current view.
  if (hovered && io.MouseWheel != 0)
    plot_zoom_at(plot.view, rect, mouse, std::pow(1.15, io.MouseWheel));
  if (active && ImGui::IsMouseDown(ImGuiMouseButton_Middle) &&
      (io.MouseDelta.x != 0 || io.MouseDelta.y != 0))
    plot_pan_pixels(plot.view, io.MouseDelta.x, io.MouseDelta.y);
  // Shift-drag draws a strip's line; it is made when the button comes up.
  StripState& strip = state.strip;
  if (hovered && ImGui::IsMouseClicked(ImGuiMouseButton_Left) && io.KeyShift) {
    strip.dragging = true;
    strip.from = strip.to = screen_to_space(plot.view, rect, mouse);
  } else if (strip.dragging && ImGui::IsMouseDown(ImGuiMouseButton_Left)) {
    strip.to = screen_to_space(plot.view, rect, mouse);
  } else if (strip.dragging) {
    strip.dragging = false;
    const Vec2d a = space_to_screen(plot.view, rect, strip.from),
                b = space_to_screen(plot.view, rect, strip.to);
    if (std::hypot(a.x - b.x, a.y - b.y) >= kMinStripPx)  // a shift-click alone makes none
      editor_make_strip(state, engine, strip.from, strip.to);
  } else if (hovered && ImGui::IsMouseClicked(ImGuiMouseButton_Left)) {
    editor_clear_strip(state);  // a plain click goes back to one synthesis
    state.dragging_synthesis = true;
    editor_synthesize_at(state, engine, screen_to_space(plot.view, rect, mouse), false);
  } else if (state.dragging_synthesis && active && ImGui::IsMouseDown(ImGuiMouseButton_Left) &&
             (io.MouseDelta.x != 0 || io.MouseDelta.y != 0)) {
    // One synthesis per frame while the cursor moves; keep the phase so it morphs.
    editor_synthesize_at(state, engine, screen_to_space(plot.view, rect, mouse), true);
  }
  if (!ImGui::IsMouseDown(ImGuiMouseButton_Left)) state.dragging_synthesis = false;
  plot.hovered = hovered ? plot_hit_test(pts, plot.view, rect, mouse, kPickRadiusPx) : -1;
  if (hovered && ImGui::IsMouseClicked(ImGuiMouseButton_Right) && plot.hovered >= 0)
    editor_preview_sample(state, engine, plot.hovered);

  // --- Drawing.
  dl->PushClipRect(origin, ImVec2(origin.x + size.x, origin.y + size.y), true);
  double q_lo = 0, q_hi = 1;
  const QuantityColumn* quantity = nullptr;
  if (plot.color_mode == ColorMode::Quantity && plot.quantity >= 0 &&
      plot.quantity < static_cast<int>(s.quantities.size())) {
    quantity = &s.quantities[plot.quantity];
    quantity_range(*quantity, q_lo, q_hi);
  }
  // The chosen quantity's direction in this projection: named on the axis it follows.
  plot.quantity_direction = quantity && !quantity->constant
                                ? quantity_direction(pts, quantity->values)
                                : QuantityDirection{};
  const std::string q_name = quantity ? quantity->name : "";
  plot.axis_labels[0] = quantity_axis_label(
      "horizontal: semantic " + plot_axis_name(dims > 2 ? plot.axes.horizontal : 0), q_name,
      plot.quantity_direction, false);
  plot.axis_labels[1] =
      quantity_axis_label("vertical: semantic " + plot_axis_name(dims > 2 ? plot.axes.vertical : 1),
                          q_name, plot.quantity_direction, true);
  draw_axes(dl, plot.view, rect, plot.axis_labels[0], plot.axis_labels[1]);
  if (plot.show_influence) {
    editor_influence_radii(*space);
    for (size_t i = 0; i < s.points.size(); ++i) {
      if (!plot.show_dense && s.points[i].kind == PointKind::DenseSample) continue;
      const float rad = static_cast<float>(space->influence_radius[i] * plot.view.pixels_per_unit);
      if (rad < 1) continue;
      const unsigned c = point_colour(s, plot, static_cast<int>(i), q_lo, q_hi);
      dl->AddCircleFilled(to_im(space_to_screen(plot.view, rect, pts[i])), rad, with_alpha(c, 28),
                          20);
    }
  }
  // Dense samples under source clips.
  if (plot.show_dense)
    for (size_t i = 0; i < s.points.size(); ++i) {
      if (s.points[i].kind != PointKind::DenseSample) continue;
      const Vec2d p = space_to_screen(plot.view, rect, pts[i]);
      if (!rect.contains(p)) continue;
      const unsigned c = with_alpha(point_colour(s, plot, static_cast<int>(i), q_lo, q_hi), 150);
      dl->AddRectFilled(ImVec2(static_cast<float>(p.x) - 1.5f, static_cast<float>(p.y) - 1.5f),
                        ImVec2(static_cast<float>(p.x) + 1.5f, static_cast<float>(p.y) + 1.5f), c);
    }
  for (size_t i = 0; i < s.points.size(); ++i) {
    if (s.points[i].kind != PointKind::SourceClip) continue;
    const ImVec2 p = to_im(space_to_screen(plot.view, rect, pts[i]));
    dl->AddCircleFilled(p, 5, point_colour(s, plot, static_cast<int>(i), q_lo, q_hi), 12);
    dl->AddCircle(p, 5.5f, IM_COL32(255, 255, 255, 220), 12, 1.2f);
  }
  // The previewed sample.
  if (state.preview.active && state.preview.point >= 0 &&
      state.preview.point < static_cast<int>(pts.size()))
    dl->AddCircle(to_im(space_to_screen(plot.view, rect, pts[state.preview.point])), 9,
                  IM_COL32(80, 255, 160, 255), 16, 2);
  // Pins.
  for (const PinnedPoint& pin : space->pins) {
    const Vec2d at = pin.coords.size() > 2 ? plot_position_of(pin.coords, plot.axes) : pin.at;
    const ImVec2 p = to_im(space_to_screen(plot.view, rect, at));
    dl->AddQuadFilled(ImVec2(p.x, p.y - 6), ImVec2(p.x + 6, p.y), ImVec2(p.x, p.y + 6),
                      ImVec2(p.x - 6, p.y),
                      pin.selected ? IM_COL32(255, 90, 200, 255) : IM_COL32(160, 90, 140, 255));
    dl->AddText(ImVec2(p.x + 8, p.y - 7), IM_COL32(255, 190, 230, 255), pin.name.c_str());
  }
  draw_control_overlays(dl, s, plot, rect, state.target);
  // The strip: its line while it is drawn, and a dot at each of its motions once made.
  if (strip.dragging || strip.active) {
    const ImVec2 a = to_im(space_to_screen(plot.view, rect, strip.from));
    const ImVec2 b = to_im(space_to_screen(plot.view, rect, strip.to));
    dl->AddLine(a, b, IM_COL32(255, 170, 60, strip.dragging ? 160 : 230), 2.0f);
    const int n =
        strip.dragging ? std::clamp(strip.count, 2, 50) : static_cast<int>(strip.points.size());
    for (int i = 0; i < n; ++i) {
      const float t = n > 1 ? static_cast<float>(i) / (n - 1) : 0.0f;
      dl->AddCircleFilled(ImVec2(a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)), 4.0f,
                          IM_COL32(255, 170, 60, 255), 12);
    }
  }
  // The synthesis marker, lines and rings at its k neighbours (thicker = heavier), and a
  // box listing their weights beside the marker (neighbours are often too close together
  // for labels on the lines).
  if (state.synth.active && !state.strip.active) {
    const ImVec2 m = to_im(space_to_screen(plot.view, rect, state.synth.at));
    const SynthesisResult& out = state.synth.output;
    plot.blend =
        blend_rows(out.neighbors, out.weights, s.point_names, static_cast<int>(pts.size()));
    for (const BlendRow& b : plot.blend) {
      const ImVec2 q = to_im(space_to_screen(plot.view, rect, pts[b.point]));
      const ImU32 c = IM_COL32(255, 255, 255, static_cast<int>(80 + 175 * b.weight));
      dl->AddLine(m, q, c, 1.0f + 3.0f * static_cast<float>(b.weight));
      dl->AddCircle(q, 4.0f + 5.0f * static_cast<float>(b.weight), c, 12, 1.5f);
    }
    dl->AddCircleFilled(
        m, 6, out.outside_data ? IM_COL32(255, 80, 80, 255) : IM_COL32(255, 255, 255, 255), 16);
    dl->AddCircle(m, 9, IM_COL32(255, 60, 60, 255), 16, 2);
    plot.blend_list = blend_list_lines(plot.blend, 8);
    const std::vector<std::string>& rows = plot.blend_list;
    if (!rows.empty()) {
      float w = 0;
      for (const std::string& r : rows) w = std::max(w, ImGui::CalcTextSize(r.c_str()).x);
      const float h = 15.0f * rows.size();
      // Right of and below the marker, flipped to stay inside the canvas.
      float bx = m.x + 14, by = m.y + 10;
      if (bx + w + 8 > rect.x1) bx = m.x - 14 - w - 8;
      if (by + h + 6 > rect.y1) by = m.y - 10 - h - 6;
      bx = std::clamp(bx, static_cast<float>(rect.x0) + 2, static_cast<float>(rect.x1) - w - 10);
      by = std::clamp(by, static_cast<float>(rect.y0) + 2, static_cast<float>(rect.y1) - h - 8);
      dl->AddRectFilled(ImVec2(bx, by), ImVec2(bx + w + 8, by + h + 6), IM_COL32(20, 22, 26, 200),
                        4);
      for (size_t i = 0; i < rows.size(); ++i)
        dl->AddText(ImVec2(bx + 4, by + 3 + 15.0f * i), IM_COL32(255, 255, 210, 235),
                    rows[i].c_str());
    }
  } else {
    plot.blend.clear(), plot.blend_list.clear();
  }
  if (state.options.show_legend) {
    // A source clip hidden costs as much as 25 dense samples.
    std::vector<Vec2d> on_screen;
    std::vector<double> weights;
    for (size_t i = 0; i < pts.size(); ++i) {
      const bool source = s.points[i].kind == PointKind::SourceClip;
      if (!plot.show_dense && !source) continue;
      on_screen.push_back(space_to_screen(plot.view, rect, pts[i]));
      weights.push_back(source ? 25.0 : 1.0);
    }
    draw_legend(dl, s, plot, rect, on_screen, weights, q_lo, q_hi);
  }
  dl->PopClipRect();
  if (plot.hovered >= 0) {
    const PlotPoint& p = s.points[plot.hovered];
    ImGui::BeginTooltip();
    ImGui::Text("%s", s.point_names[plot.hovered].c_str());
    const char* kind = p.kind == PointKind::SourceClip ? "source clip" : "dense sample";
    if (dims > 2)
      ImGui::Text("%s  %s", kind,
                  coordinates_text(space_point_coordinates(s, plot.hovered)).c_str());
    else
      ImGui::Text("%s  (%.4g, %.4g)", kind, p.x, p.y);
    if (p.label >= 0 && p.label < static_cast<int>(s.labels.size()))
      ImGui::Text("label: %s", s.labels[p.label].c_str());
    ImGui::TextDisabled("right-click to preview");
    ImGui::EndTooltip();
  } else if (hovered) {
    const Vec2d at = screen_to_space(plot.view, rect, mouse);
    if (dims > 2)  // the point a click here synthesises at
      ImGui::SetTooltip("%s", coordinates_text(space_point_at(s, plot.axes, at)).c_str());
    else
      ImGui::SetTooltip("(%.4g, %.4g)", at.x, at.y);
  }
}

}  // namespace manimo::ui
