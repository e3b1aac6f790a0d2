#include "ui/model/target_gizmo.h"

#include <Eigen/Dense>

namespace manimo::ui {

namespace {
Eigen::Matrix4d view_projection(const render::ViewportImage& image) {
  Eigen::Matrix4d m;
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) m(r, c) = image.view_projection[4 * c + r];
  return m;
}

// The clip-space point of `world`, or false when it is behind the camera.
bool clip_of(const render::ViewportImage& image, const std::array<double, 3>& world,
             Eigen::Vector4d& clip) {
  if (!image.has_camera || image.width_px <= 0 || image.height_px <= 0) return false;
  clip = view_projection(image) * Eigen::Vector4d(world[0], world[1], world[2], 1.0);
  return clip.w() > 1e-9;
}

// The world point at pixel (px, py) and normalised depth z.
Eigen::Vector3d unproject(const render::ViewportImage& image, double px, double py, double z) {
  const Eigen::Vector4d ndc(2.0 * px / image.width_px - 1.0, 1.0 - 2.0 * py / image.height_px, z,
                            1.0);
  const Eigen::Vector4d w = view_projection(image).inverse() * ndc;
  return w.head<3>() / w.w();
}
}  // namespace

bool gizmo_pixel_of(const render::ViewportImage& image, const std::array<double, 3>& world,
                    double& px, double& py) {
  Eigen::Vector4d clip;
  if (!clip_of(image, world, clip)) return false;
  px = (clip.x() / clip.w() + 1.0) * 0.5 * image.width_px;
  py = (1.0 - clip.y() / clip.w()) * 0.5 * image.height_px;
  return true;
}

std::array<double, 3> gizmo_world_move(const render::ViewportImage& image,
                                       const std::array<double, 3>& world, double ax, double ay,
                                       double bx, double by) {
  Eigen::Vector4d clip;
  if (!clip_of(image, world, clip)) return {0, 0, 0};
  const double z = clip.z() / clip.w();
  const Eigen::Vector3d d = unproject(image, bx, by, z) - unproject(image, ax, ay, z);
  return {d.x(), d.y(), d.z()};
}

std::array<double, 3> body_move_of(const std::array<double, 3>& move,
                                   const std::array<double, 3>& x_world,
                                   const std::array<double, 3>& z_world) {
  auto dot = [&](const std::array<double, 3>& a) {
    return move[0] * a[0] + move[1] * a[1] + move[2] * a[2];
  };
  return {dot(x_world), move[1], dot(z_world)};
}

}  // namespace manimo::ui
