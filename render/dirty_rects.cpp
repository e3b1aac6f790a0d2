#include "render/dirty_rects.h"

#include <algorithm>
#include <cmath>

namespace manimo::render {

bool operator==(const DirtyRect& a, const DirtyRect& b) {
  return a.x0 == b.x0 && a.y0 == b.y0 && a.x1 == b.x1 && a.y1 == b.y1;
}

bool rect_is_empty(const DirtyRect& r) { return r.x1 <= r.x0 || r.y1 <= r.y0; }

float rect_area(const DirtyRect& r) { return rect_is_empty(r) ? 0 : (r.x1 - r.x0) * (r.y1 - r.y0); }

DirtyRect rect_union(const DirtyRect& a, const DirtyRect& b) {
  if (rect_is_empty(a)) return rect_is_empty(b) ? DirtyRect{} : b;
  if (rect_is_empty(b)) return a;
  return {std::min(a.x0, b.x0), std::min(a.y0, b.y0), std::max(a.x1, b.x1), std::max(a.y1, b.y1)};
}

DirtyRect rect_intersection(const DirtyRect& a, const DirtyRect& b) {
  const DirtyRect r{std::max(a.x0, b.x0), std::max(a.y0, b.y0), std::min(a.x1, b.x1),
                    std::min(a.y1, b.y1)};
  return rect_is_empty(r) ? DirtyRect{} : r;
}

bool rects_touch(const DirtyRect& a, const DirtyRect& b) {
  return a.x0 <= b.x1 && b.x0 <= a.x1 && a.y0 <= b.y1 && b.y0 <= a.y1;
}

std::vector<DirtyRect> merge_dirty_rects(std::vector<DirtyRect> rects, int max_rects) {
  // max_rects < 1 would ask for a merge of a single rectangle with a partner it lacks.
  const size_t cap = size_t(std::max(max_rects, 1));
  rects.erase(std::remove_if(rects.begin(), rects.end(), rect_is_empty), rects.end());
  for (;;) {
    bool merged = false;
    for (size_t i = 0; i < rects.size() && !merged; ++i)
      for (size_t j = i + 1; j < rects.size() && !merged; ++j)
        if (rects_touch(rects[i], rects[j])) {
          rects[i] = rect_union(rects[i], rects[j]);
          rects.erase(rects.begin() + long(j));
          merged = true;
        }
    if (merged) continue;  // the union may now touch a rectangle seen earlier
    if (rects.size() <= cap) break;
    size_t bi = 0, bj = 1;
    float best_waste = INFINITY;
    for (size_t i = 0; i < rects.size(); ++i)
      for (size_t j = i + 1; j < rects.size(); ++j) {
        const float waste =
            rect_area(rect_union(rects[i], rects[j])) - rect_area(rects[i]) - rect_area(rects[j]);
        if (waste < best_waste) best_waste = waste, bi = i, bj = j;
      }
    rects[bi] = rect_union(rects[bi], rects[bj]);
    rects.erase(rects.begin() + long(bj));
  }
  return rects;
}

DirtyRect rect_display_to_pixels(const DirtyRect& r, float origin_x, float origin_y, float scale_x,
                                 float scale_y, int width_px, int height_px) {
  if (rect_is_empty(r)) return {};
  const DirtyRect px{
      std::floor((r.x0 - origin_x) * scale_x), std::floor((r.y0 - origin_y) * scale_y),
      std::ceil((r.x1 - origin_x) * scale_x), std::ceil((r.y1 - origin_y) * scale_y)};
  return rect_intersection(px, DirtyRect{0, 0, float(width_px), float(height_px)});
}

std::vector<DirtyRect> rect_subtract(const DirtyRect& a, const DirtyRect& b) {
  if (rect_is_empty(a)) return {};
  const DirtyRect cut = rect_intersection(a, b);
  if (rect_is_empty(cut)) return {a};
  std::vector<DirtyRect> out;
  for (const DirtyRect& r :
       {DirtyRect{a.x0, a.y0, a.x1, cut.y0}, DirtyRect{a.x0, cut.y1, a.x1, a.y1},
        DirtyRect{a.x0, cut.y0, cut.x0, cut.y1}, DirtyRect{cut.x1, cut.y0, a.x1, cut.y1}})
    if (!rect_is_empty(r)) out.push_back(r);
  return out;
}

DirtyRect quad_covered_pixels(const DirtyRect& quad, const DirtyRect& clip, int fb_h) {
  if (rect_is_empty(quad) || rect_is_empty(clip)) return {};
  // ImGui_ImplOpenGL3_RenderDrawData: glScissor((int)x0, (int)(fb_h - y1), (int)(x1 - x0),
  // (int)(y1 - y0)), GL rows counted from the bottom.
  const int sx = int(clip.x0), sw = int(clip.x1 - clip.x0);
  const int sy_gl = int(float(fb_h) - clip.y1), sh = int(clip.y1 - clip.y0);
  const DirtyRect scissor{float(sx), float(fb_h - (sy_gl + sh)), float(sx + sw),
                          float(fb_h - sy_gl)};
  const DirtyRect inner{std::ceil(quad.x0), std::ceil(quad.y0), std::floor(quad.x1),
                        std::floor(quad.y1)};
  return rect_intersection(inner, scissor);
}

ScissorBox scissor_box(const DirtyRect& r, int framebuffer_height_px) {
  if (rect_is_empty(r)) return {};
  return {int(r.x0), framebuffer_height_px - int(r.y1), int(r.x1 - r.x0), int(r.y1 - r.y0)};
}

}  // namespace manimo::render
