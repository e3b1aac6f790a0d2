#include "app/platform/screenshot.h"

#include <glad/gl.h>
#include <stb_image_write.h>

#include <algorithm>
#include <vector>

#include "core/base/atomic_file.h"

namespace manimo::app {

namespace {
void append_bytes(void* context, void* data, int size) {
  auto* out = static_cast<std::string*>(context);
  out->append(static_cast<const char*>(data), static_cast<size_t>(size));
}
}  // namespace

Status screenshot_write_png(const std::string& path, int width_px, int height_px) {
  if (width_px <= 0 || height_px <= 0) return Error{"cannot take a screenshot of an empty window"};
  std::vector<unsigned char> pixels(static_cast<size_t>(width_px) * height_px * 3);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  glReadBuffer(GL_BACK);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width_px, height_px, GL_RGB, GL_UNSIGNED_BYTE, pixels.data());
  // GL rows start at the bottom; PNG rows start at the top.
  const size_t stride = static_cast<size_t>(width_px) * 3;
  std::vector<unsigned char> top_down(pixels.size());
  for (int y = 0; y < height_px; ++y)
    std::copy_n(pixels.data() + (height_px - 1 - y) * stride, stride, top_down.data() + y * stride);
  std::string png;
  if (!stbi_write_png_to_func(append_bytes, &png, width_px, height_px, 3, top_down.data(),
                              int(stride)))
    return Error{"cannot encode the screenshot as PNG"};
  return write_file_atomically(path, png);
}

}  // namespace manimo::app
