#include "app/platform/direct_view.h"

#include <imgui.h>

#include <cmath>

namespace manimo::app {

void direct_view_draw(const ImDrawList*, const ImDrawCmd* cmd) {
  auto* d = static_cast<DirectView*>(cmd->UserCallbackData);
  const ImDrawData* dd = ImGui::GetDrawData();
  if (!d || !d->renderer || !dd) return;
  const render::ViewRenderer& v = *d->renderer;
  const ImVec2 off = dd->DisplayPos, scale = dd->FramebufferScale;
  const int fb_h = int(dd->DisplaySize.y * scale.y);
  // The scissor box exactly as ImGui_ImplOpenGL3_RenderDrawData makes it of a clip rectangle.
  const ImVec2 clip_min((cmd->ClipRect.x - off.x) * scale.x, (cmd->ClipRect.y - off.y) * scale.y);
  const ImVec2 clip_max((cmd->ClipRect.z - off.x) * scale.x, (cmd->ClipRect.w - off.y) * scale.y);
  if (clip_max.x <= clip_min.x || clip_max.y <= clip_min.y) return;
  render::ViewTarget t;
  t.scissor_x = int(clip_min.x);
  t.scissor_y = int(float(fb_h) - clip_max.y);
  t.scissor_width = int(clip_max.x - clip_min.x);
  t.scissor_height = int(clip_max.y - clip_min.y);
  // The view's rectangle, at the size it was updated to, y up from the bottom.
  const float x0 = std::round((d->x - off.x) * scale.x), y0 = std::round((d->y - off.y) * scale.y);
  t.width = int(std::lround(float(v.width_px) * scale.x));
  t.height = int(std::lround(float(v.height_px) * scale.y));
  t.x = int(x0);
  t.y = fb_h - int(y0) - t.height;
  render::view_renderer_render(*d->renderer, t);
  ++d->draws;
}

bool bound_framebuffer_can_show_view() {
  while (glGetError() != GL_NO_ERROR) {
  }
  GLint framebuffer = 0;
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &framebuffer);
  GLint depth_bits = 0, alpha_bits = 0;
  glGetFramebufferAttachmentParameteriv(GL_DRAW_FRAMEBUFFER,
                                        framebuffer == 0 ? GL_DEPTH : GL_DEPTH_ATTACHMENT,
                                        GL_FRAMEBUFFER_ATTACHMENT_DEPTH_SIZE, &depth_bits);
  glGetFramebufferAttachmentParameteriv(GL_DRAW_FRAMEBUFFER,
                                        framebuffer == 0 ? GL_BACK_LEFT : GL_COLOR_ATTACHMENT0,
                                        GL_FRAMEBUFFER_ATTACHMENT_ALPHA_SIZE, &alpha_bits);
  if (glGetError() != GL_NO_ERROR) return false;  // no such attachment at all
  return depth_bits > 0 && alpha_bits > 0;
}

}  // namespace manimo::app
