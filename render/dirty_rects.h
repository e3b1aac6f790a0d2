// Rectangle maths for redrawing only part of a window: union, intersection, merging a
// frame's damage into a few disjoint rectangles, snapping to whole pixels and GL scissor
// boxes. Plain data, no GL: the UI compositor (app/platform/ui_compositor.h) draws with these.
#pragma once
#include <vector>

namespace manimo::render {

// An axis-aligned screen rectangle [x0, x1) x [y0, y1), y down, in ImGui display units or
// framebuffer pixels (the function names say which). Empty when x1 <= x0 or y1 <= y0; the
// functions below return empty results as DirtyRect{} (all zero).
struct DirtyRect {
  float x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};

bool operator==(const DirtyRect& a, const DirtyRect& b);
inline bool operator!=(const DirtyRect& a, const DirtyRect& b) { return !(a == b); }

bool rect_is_empty(const DirtyRect& r);
float rect_area(const DirtyRect& r);  // 0 for an empty rectangle
// The bounding box of both; an empty operand is ignored.
DirtyRect rect_union(const DirtyRect& a, const DirtyRect& b);
// The common part; DirtyRect{} when they do not overlap (rectangles that only share an
// edge have no pixel in common).
DirtyRect rect_intersection(const DirtyRect& a, const DirtyRect& b);
// True when two non-empty rectangles overlap or share an edge or a corner.
bool rects_touch(const DirtyRect& a, const DirtyRect& b);

// A frame's damage as at most `max_rects` (>= 1; smaller counts as 1) disjoint rectangles
// that cover every input rectangle. Overlapping or touching rectangles are always merged
// (a pixel in two passes would be drawn twice); beyond `max_rects`, the pair whose bounding
// box adds the least area is merged (each rectangle costs one pass over every draw list).
// Empty inputs are dropped. Result order follows the first rectangle of each group.
std::vector<DirtyRect> merge_dirty_rects(std::vector<DirtyRect> rects, int max_rects);

// A rectangle in display units (ImGui's coordinates: `display_origin` is the display's top
// left, `scale` framebuffer pixels per unit) as whole framebuffer pixels, rounded outwards
// so that every partly covered pixel is inside, and clipped to [0, width_px) x [0, height_px).
DirtyRect rect_display_to_pixels(const DirtyRect& display_rect, float origin_x, float origin_y,
                                 float scale_x, float scale_y, int width_px, int height_px);

// `a` minus `b` as at most four disjoint rectangles (the bands above and below `b`, then
// left and right of it), covering exactly the pixels of `a` outside `b`.
std::vector<DirtyRect> rect_subtract(const DirtyRect& a, const DirtyRect& b);

// The whole framebuffer pixels (y down) a quad at `quad_px` certainly paints when the ImGui
// OpenGL backend draws it clipped to `clip_px` (its clip rectangle in framebuffer pixels):
// the quad rounded inwards, cut to the scissor box the backend makes of the clip, to the int
// as it computes it. An opaque image paints these whatever lay under it.
DirtyRect quad_covered_pixels(const DirtyRect& quad_px, const DirtyRect& clip_px,
                              int framebuffer_height_px);

// glScissor's arguments for a pixel rectangle: GL counts y upwards from the bottom.
struct ScissorBox {
  int x = 0, y = 0, width = 0, height = 0;
};
ScissorBox scissor_box(const DirtyRect& rect_px, int framebuffer_height_px);

}  // namespace manimo::render
