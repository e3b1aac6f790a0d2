// The wrist target's gizmo in the 3D view: where the target shows in the view's image, and
// which world move a drag of it from one pixel to another means (in the plane through the
// target that faces the camera), from the camera the image was drawn with. Plain math on
// render::ViewportImage, no GL.
#pragma once
#include <array>

#include "render/scene/scene.h"

namespace manimo::ui {

constexpr double kGizmoPickPx = 14;  // a press this close to the marker drags it

// Pixels from the image's top-left corner; false when the image has no camera or the point
// is behind it.
bool gizmo_pixel_of(const render::ViewportImage& image, const std::array<double, 3>& world,
                    double& px, double& py);

// The world move (cm) that carries the point at `world` from pixel (ax, ay) to (bx, by) of the
// image, at the point's depth. Zero when the image has no camera.
std::array<double, 3> gizmo_world_move(const render::ViewportImage& image,
                                       const std::array<double, 3>& world, double ax, double ay,
                                       double bx, double by);

// A world move in the body frame whose x and z axes are `x_world`, `z_world` (y is up).
std::array<double, 3> body_move_of(const std::array<double, 3>& move,
                                   const std::array<double, 3>& x_world,
                                   const std::array<double, 3>& z_world);

}  // namespace manimo::ui
