// Saves what the window shows: reads the default framebuffer's back buffer (call after
// ImGui has rendered and before the swap) and writes it as a PNG, atomically.
#pragma once
#include <string>

#include "core/base/result.h"

namespace manimo::app {

Status screenshot_write_png(const std::string& path, int width_px, int height_px);

}  // namespace manimo::app
