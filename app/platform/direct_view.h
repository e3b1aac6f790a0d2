// The 3D view drawn straight into the window, from an ImGui draw callback the ui puts where
// its image would go: no offscreen texture, so a software rasteriser is spared one textured
// pass over every pixel of the view. The callback paints exactly the scissor box the ImGui
// OpenGL backend would make of its command's clip rectangle (the ui compositor counts on that
// to skip clearing under it) into whatever framebuffer ImGui draws into, which needs a depth
// buffer and an alpha channel (the ground's shadows are gathered in it).
#pragma once
#include "render/view_renderer.h"

struct ImDrawList;
struct ImDrawCmd;

namespace manimo::app {

// What the callback draws: the renderer after this frame's view_renderer_update, and where
// the ui shows the view (its ViewRequest's x, y). Outlives the frame's ImGui rendering.
struct DirectView {
  render::ViewRenderer* renderer = nullptr;
  float x = 0, y = 0;  // the view's top-left corner, ImGui display units
  long draws = 0;      // times the callback drew something (a dirty rectangle each)
};

// An ImDrawCallback: cmd->UserCallbackData is a DirectView*. Call only from ImGui's OpenGL
// backend rendering the current ImGui::GetDrawData().
void direct_view_draw(const ImDrawList* list, const ImDrawCmd* cmd);

// Whether the view can be drawn into the framebuffer bound now: it has a depth buffer and
// an alpha channel.
bool bound_framebuffer_can_show_view();

}  // namespace manimo::app
