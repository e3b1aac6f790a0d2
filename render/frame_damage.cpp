#include "render/frame_damage.h"

#include <cmath>
#include <utility>

namespace manimo::render {

DirtyRect draw_list_bounds(const std::vector<DrawCommandExtent>& commands,
                           const DirtyRect& display) {
  DirtyRect drawn;
  // A command whose triangles lie outside its clip draws nothing: it adds no area.
  for (const DrawCommandExtent& c : commands)
    drawn = rect_union(drawn, rect_intersection(c.vertex_bounds, c.clip));
  if (rect_is_empty(drawn)) return {};
  // Anti-aliased edges reach a pixel beyond the vertices.
  const DirtyRect grown{std::floor(drawn.x0) - 1, std::floor(drawn.y0) - 1, std::ceil(drawn.x1) + 1,
                        std::ceil(drawn.y1) + 1};
  return rect_intersection(grown, display);
}

FrameDamage frame_damage_next(DamageHistory& history, std::vector<DrawListSummary> lists,
                              int width_px, int height_px) {
  FrameDamage out;
  if (width_px <= 0 || height_px <= 0) return out;
  const float window_area = float(width_px) * float(height_px);
  bool full = history.force_full || width_px != history.width_px ||
              height_px != history.height_px || lists.size() != history.lists.size();
  for (size_t i = 0; i < lists.size() && !full; ++i)
    full = lists[i].owner != history.lists[i].owner;
  if (!full) {
    std::vector<DirtyRect> dirty;
    for (size_t i = 0; i < lists.size(); ++i) {
      const DrawListSummary& now = lists[i];
      const DrawListSummary& before = history.lists[i];
      if (now.content_hash != before.content_hash) {
        dirty.push_back(now.bounds_px);
        dirty.push_back(before.bounds_px);  // where it was drawn before (a window that moved)
      } else if (now.shows_live_texture) {
        // The same vertices: only the live pixels changed (and whatever lies over them).
        dirty.push_back(rect_is_empty(now.live_bounds_px) ? now.bounds_px : now.live_bounds_px);
      }
    }
    out.dirty_px = merge_dirty_rects(std::move(dirty), kMaxDirtyRects);
    float dirty_area = 0;
    for (const DirtyRect& r : out.dirty_px) dirty_area += rect_area(r);
    full = dirty_area > kFullRedrawAreaFraction * window_area;
  }
  if (full) out.dirty_px = {DirtyRect{0, 0, float(width_px), float(height_px)}};
  out.full = full;
  float redrawn_area = 0;
  for (const DirtyRect& r : out.dirty_px) redrawn_area += rect_area(r);
  out.redrawn_fraction = redrawn_area / window_area;

  history.lists = std::move(lists);
  history.width_px = width_px;
  history.height_px = height_px;
  history.force_full = false;
  return out;
}

}  // namespace manimo::render
