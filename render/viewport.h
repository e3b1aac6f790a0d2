// An offscreen framebuffer the 3D view draws into: an RGBA8 colour texture (shown by the
// ui as an ImGui::Image) and a depth renderbuffer. Resizing keeps the texture's GL name,
// so an image the ui recorded earlier in the frame stays valid.
#pragma once
#include <glad/gl.h>

#include "core/base/result.h"
#include "render/scene/scene.h"

namespace manimo::render {

// Valid after viewport_create succeeded and before viewport_destroy.
struct Viewport {
  GLuint framebuffer = 0;
  GLuint color_texture = 0;
  GLuint depth_buffer = 0;
  int width_px = 0, height_px = 0;
};

Status viewport_create(Viewport& vp, int width_px, int height_px);
// Reallocates storage only when the size changed; sizes are clamped to >= 1.
void viewport_resize(Viewport& vp, int width_px, int height_px);
// Binds the framebuffer and sets glViewport to its size.
void viewport_bind(const Viewport& vp);
void viewport_destroy(Viewport& vp);

ViewportImage viewport_image(const Viewport& vp);

}  // namespace manimo::render
