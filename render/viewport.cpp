#include "render/viewport.h"

#include <algorithm>
#include <string>

namespace manimo::render {

namespace {
void allocate_storage(Viewport& vp) {
  glBindTexture(GL_TEXTURE_2D, vp.color_texture);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, vp.width_px, vp.height_px, 0, GL_RGBA, GL_UNSIGNED_BYTE,
               nullptr);
  glBindRenderbuffer(GL_RENDERBUFFER, vp.depth_buffer);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, vp.width_px, vp.height_px);
}
}  // namespace

Status viewport_create(Viewport& vp, int width_px, int height_px) {
  vp.width_px = std::max(width_px, 1);
  vp.height_px = std::max(height_px, 1);
  glGenFramebuffers(1, &vp.framebuffer);
  glGenTextures(1, &vp.color_texture);
  glGenRenderbuffers(1, &vp.depth_buffer);
  glBindTexture(GL_TEXTURE_2D, vp.color_texture);
  // Shown 1:1 in the ui, so nearest sampling looks the same and costs a software rasteriser less.
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  allocate_storage(vp);
  glBindFramebuffer(GL_FRAMEBUFFER, vp.framebuffer);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, vp.color_texture, 0);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, vp.depth_buffer);
  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    viewport_destroy(vp);
    return Error{"the 3D view's offscreen framebuffer is incomplete (GL status " +
                 std::to_string(status) + ")"};
  }
  return ok_status();
}

void viewport_resize(Viewport& vp, int width_px, int height_px) {
  width_px = std::max(width_px, 1);
  height_px = std::max(height_px, 1);
  if (width_px == vp.width_px && height_px == vp.height_px) return;
  vp.width_px = width_px;
  vp.height_px = height_px;
  allocate_storage(vp);  // same texture name: ImGui draw commands recorded this frame stay valid
}

void viewport_bind(const Viewport& vp) {
  glBindFramebuffer(GL_FRAMEBUFFER, vp.framebuffer);
  glViewport(0, 0, vp.width_px, vp.height_px);
}

void viewport_destroy(Viewport& vp) {
  if (vp.framebuffer) glDeleteFramebuffers(1, &vp.framebuffer);
  if (vp.color_texture) glDeleteTextures(1, &vp.color_texture);
  if (vp.depth_buffer) glDeleteRenderbuffers(1, &vp.depth_buffer);
  vp = Viewport{};
}

ViewportImage viewport_image(const Viewport& vp) {
  ViewportImage img;
  img.texture_id = vp.color_texture;
  img.width_px = vp.width_px;
  img.height_px = vp.height_px;
  return img;
}

}  // namespace manimo::render
