// Frame-to-frame damage of an ImGui frame, decided from plain summaries of its draw lists
// (app/platform/ui_compositor.cpp makes them from ImDrawData): a list that changed dirties
// where it is now and where it was, an unchanged one showing a live texture where that is;
// a reordering, a resize or the first frame redraw everything. No GL and no ImGui, so
// every case is unit-tested.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "render/dirty_rects.h"

namespace manimo::render {

// Each dirty rectangle costs one pass over every draw list.
constexpr int kMaxDirtyRects = 3;
// Above this fraction of the window, one full pass is cheaper than several partial ones.
constexpr float kFullRedrawAreaFraction = 0.85f;

// One draw command as damage sees it: the bounds of its triangles' vertices and its clip
// rectangle, both in display units.
struct DrawCommandExtent {
  DirtyRect vertex_bounds;
  DirtyRect clip;
};

// Where a list's commands can have drawn, in display units: each command's vertex bounds cut
// by its clip rectangle (window lists carry full-screen clips, so those alone say little),
// grown by one unit for anti-aliased edges, snapped outwards to whole units, clipped to
// `display`. DirtyRect{} when nothing is visible.
DirtyRect draw_list_bounds(const std::vector<DrawCommandExtent>& commands,
                           const DirtyRect& display);

// What damage tracking knows of one draw list in one frame.
struct DrawListSummary {
  std::uint64_t content_hash = 0;   // vertices, indices and commands
  std::string owner;                // its window's name: a changed sequence means reordering
  DirtyRect bounds_px;              // where it can have drawn, framebuffer pixels
  bool shows_live_texture = false;  // pixels change without its vertices changing
  // Where the live texture (or the live callback) draws, framebuffer pixels; empty: the
  // whole of bounds_px. Only this is redrawn when nothing else of the list changed (the
  // title bar around a 3D view is left alone).
  DirtyRect live_bounds_px;
};

// The previous frame as the next decision needs it. Setting force_full makes the next
// frame a full redraw (a new canvas whose pixels are undefined).
struct DamageHistory {
  std::vector<DrawListSummary> lists;  // in draw order
  int width_px = 0, height_px = 0;
  bool force_full = true;
};

// This frame's rectangles to clear and redraw (every list clipped to each), framebuffer
// pixels, disjoint. Empty when nothing changed; the whole window when `full`.
struct FrameDamage {
  std::vector<DirtyRect> dirty_px;
  bool full = false;
  float redrawn_fraction = 0;  // of the window's area
};

// Decides this frame's damage from `lists` and `history`, then makes `lists` the history.
// A window of zero area gives no damage and leaves the history alone.
FrameDamage frame_damage_next(DamageHistory& history, std::vector<DrawListSummary> lists,
                              int width_px, int height_px);

}  // namespace manimo::render
