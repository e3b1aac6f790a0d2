// What the editor hands the app each frame: the 3D view's request (render/scene/scene.h, plain
// data, no GL: the poses, trails, camera input and viewport size render/ draws) plus the
// one-shot requests only the app can carry out (write a screenshot, quit).
#pragma once
#include <string>

#include "render/scene/scene.h"

namespace manimo::ui {

struct SceneRequest {
  render::ViewRequest view;
  std::string screenshot_path;  // non-empty: write a PNG of the whole window there (F12)
  bool quit = false;
};

}  // namespace manimo::ui
