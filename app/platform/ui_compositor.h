// Redraws only what changed in the ImGui frame. ImGui's output is kept in an offscreen
// canvas; each frame the draw lists are hashed, and only the screen rectangles of lists that
// changed (or that show a live texture drawn again this frame, like the 3D view) are cleared
// and redrawn, with every list clipped to them so the stacking order stays right. The canvas
// is then copied to the window, or, where the back buffer survives a swap (probed at
// start-up), the dirty rectangles are drawn straight into it and nothing is copied. On a
// software rasteriser (Mesa llvmpipe) this keeps a static plot of thousands of points from
// being re-rasterised every frame. Only the ImGui and GL side lives here: what is dirty is
// decided by render/frame_damage.h and its rectangle maths is render/dirty_rects.h, both
// unit-tested.
#pragma once
#include <glad/gl.h>

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "render/frame_damage.h"

struct ImDrawData;
struct ImDrawList;
struct ImDrawCmd;

namespace manimo::app {

using render::DirtyRect;

// Valid after the first ui_compositor_draw; GL objects are released by ui_compositor_destroy.
struct UiCompositor {
  GLuint framebuffer = 0, color_texture = 0, depth_buffer = 0;  // the canvas (depth: for the view)
  int width_px = 0, height_px = 0;                              // the canvas's size
  render::DamageHistory history;                                // the previous frame's draw lists
  std::vector<DirtyRect> dirty;  // this frame's redrawn rectangles (for tests/stats)
  bool direct = false;           // draw into the preserved back buffer (no canvas, no copy)
  // The 3D view's draw callback when it draws straight into the window
  // (app/platform/direct_view.h): it paints all of its command's clip rectangle.
  void (*live_callback)(const ImDrawList*, const ImDrawCmd*) = nullptr;
  // The display the history's bounds were measured in (ImDrawData's pos, size, scale).
  float display_pos[2] = {0, 0}, display_size[2] = {0, 0}, display_scale[2] = {0, 0};
  long frames = 0, full_frames = 0;
  double redrawn_fraction_sum = 0;  // mean fraction of the window redrawn, for the benchmark
};

// Draws `draw_data` to the default framebuffer via the canvas. `live_texture` is the 3D
// view's (0: none), opaque everywhere; lists showing it, or calling `live_callback`, are
// redrawn when `live_changed` (its pixels changed without their vertices changing). A dirty
// rectangle is not cleared where an untinted quad of it, or the live callback, covers the
// pixels anyway.
void ui_compositor_draw(UiCompositor& c, ImDrawData* draw_data, std::uintptr_t live_texture,
                        bool live_changed);
void ui_compositor_destroy(UiCompositor& c);

// True when the default framebuffer's back buffer keeps its contents across `swap` (as
// with Mesa's software GLX path): probed with a 1-pixel mark, so the probe is invisible.
bool back_buffer_is_preserved(const std::function<void()>& swap);

}  // namespace manimo::app
