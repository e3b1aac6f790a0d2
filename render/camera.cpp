#include "render/camera.h"

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

namespace manimo::render {

namespace {
constexpr float kMaxPitchRad = 1.50f;  // just short of straight up/down, so lookAt stays defined
constexpr float kMinDistance = 1.0f;
constexpr float kMaxDistance = 15000.0f;

// The eye stays at least 1 unit above the floor (y = 0): no view from under the ground.
void keep_eye_above_floor(OrbitCamera& cam) {
  const float lowest = std::asin(std::clamp((1.0f - cam.target.y) / cam.distance, -1.0f, 1.0f));
  cam.pitch_rad = std::clamp(cam.pitch_rad, std::max(-kMaxPitchRad, lowest), kMaxPitchRad);
}

glm::vec3 to_glm(const Eigen::Vector3d& p) {
  return {static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z())};
}
}  // namespace

void bounds_add(Bounds& b, const glm::vec3& p) {
  b.min = glm::min(b.min, p);
  b.max = glm::max(b.max, p);
}

Bounds skeleton_bounds(const std::vector<SkeletonPose>& skeletons) {
  Bounds b;
  for (const SkeletonPose& s : skeletons) {
    for (const Eigen::Vector3d& p : s.joint_positions) bounds_add(b, to_glm(p));
    for (const Eigen::Vector3d& p : s.end_sites) bounds_add(b, to_glm(p));
  }
  return b;
}

glm::vec3 camera_eye(const OrbitCamera& cam) {
  const float cp = std::cos(cam.pitch_rad);
  const glm::vec3 dir{cp * std::sin(cam.yaw_rad), std::sin(cam.pitch_rad),
                      cp * std::cos(cam.yaw_rad)};
  return cam.target + cam.distance * dir;
}

glm::mat4 camera_view(const OrbitCamera& cam) {
  return glm::lookAt(camera_eye(cam), cam.target, glm::vec3(0, 1, 0));
}

glm::mat4 camera_projection(const OrbitCamera& cam, float aspect) {
  return glm::perspective(cam.fov_y_rad, std::max(aspect, 1e-3f), cam.near_plane, cam.far_plane);
}

void camera_orbit(OrbitCamera& cam, float dx_px, float dy_px) {
  // Dragging right turns the scene to the right, i.e. the camera moves left around it.
  cam.yaw_rad -= dx_px * cam.orbit_rad_per_px;
  cam.yaw_rad = std::remainder(cam.yaw_rad, 2.0f * 3.14159265f);
  cam.pitch_rad =
      std::clamp(cam.pitch_rad + dy_px * cam.orbit_rad_per_px, -kMaxPitchRad, kMaxPitchRad);
  keep_eye_above_floor(cam);
}

void camera_pan(OrbitCamera& cam, float dx_px, float dy_px, float viewport_height_px) {
  if (viewport_height_px <= 0) return;
  const float units_per_px =
      2.0f * cam.distance * std::tan(cam.fov_y_rad * 0.5f) / viewport_height_px;
  const glm::vec3 forward = glm::normalize(cam.target - camera_eye(cam));
  const glm::vec3 right = glm::normalize(glm::cross(forward, glm::vec3(0, 1, 0)));
  const glm::vec3 up = glm::cross(right, forward);
  // The scene follows the cursor: dragging right moves the target left, down moves it up.
  cam.target += (-dx_px * right + dy_px * up) * units_per_px;
}

void camera_zoom(OrbitCamera& cam, float steps) {
  cam.distance = std::clamp(cam.distance * std::pow(cam.zoom_factor_per_step, steps), kMinDistance,
                            kMaxDistance);
}

void camera_frame(OrbitCamera& cam, const Bounds& box, float aspect) {
  if (box.empty()) return;
  cam.target = 0.5f * (box.min + box.max);
  // A little margin so the feet and head do not touch the edges.
  const float radius = 1.08f * std::max(0.5f * glm::length(box.max - box.min), 1.0f);
  const float half_fov_y = cam.fov_y_rad * 0.5f;
  const float half_fov_x = std::atan(std::tan(half_fov_y) * std::max(aspect, 1e-3f));
  // A sphere of this radius fits in the narrower of the two view angles.
  cam.distance =
      std::clamp(radius / std::sin(std::min(half_fov_x, half_fov_y)), kMinDistance, kMaxDistance);
  cam.far_plane = std::max(20000.0f, cam.distance * 20.0f);
}

void camera_follow(OrbitCamera& cam, const glm::vec3& root) {
  cam.target.x = root.x;
  cam.target.z = root.z;
}

void camera_preset(OrbitCamera& cam, ViewPreset preset) {
  // A little above the horizon for Front and Side, so the ground reads as a floor; Top as
  // steep as the orbit allows.
  constexpr float kHalfPi = 1.5707963f;  // Side: yaw a quarter turn
  switch (preset) {
    case ViewPreset::None:
      return;
    case ViewPreset::Front:
      cam.yaw_rad = 0.0f, cam.pitch_rad = 0.1f;
      return;
    case ViewPreset::Side:
      cam.yaw_rad = kHalfPi, cam.pitch_rad = 0.1f;
      return;
    case ViewPreset::Top:
      cam.yaw_rad = 0.0f, cam.pitch_rad = kMaxPitchRad;
      return;
  }
}

void camera_apply(OrbitCamera& cam, const ViewRequest& request) {
  const float aspect =
      request.height_px > 0 ? float(request.width_px) / float(request.height_px) : 1.0f;
  const CameraInput& in = request.camera;
  if (in.reset_requested) {
    const OrbitCamera defaults;
    cam.yaw_rad = defaults.yaw_rad;
    cam.pitch_rad = defaults.pitch_rad;
    camera_frame(cam, skeleton_bounds(request.skeletons), aspect);
  } else if (in.frame_requested) {
    camera_frame(cam, skeleton_bounds(request.skeletons), aspect);
  }
  if (in.preset != ViewPreset::None) {
    camera_preset(cam, in.preset);
    camera_frame(cam, skeleton_bounds(request.skeletons), aspect);
  }
  if (request.camera_mode == CameraMode::FollowRoot && !request.skeletons.empty()) {
    // Every skeleton shown side by side is followed (their roots' mean), and the view
    // backs off when they no longer fit, so neither walks out of the picture.
    glm::vec3 sum(0);
    int followed = 0;
    std::vector<SkeletonPose> shown;
    for (const SkeletonPose& s : request.skeletons) {
      if (s.ghost || s.follow_joint < 0 ||
          s.follow_joint >= static_cast<int>(s.joint_positions.size()))
        continue;
      sum += to_glm(s.joint_positions[s.follow_joint]);
      ++followed;
      shown.push_back(s);
    }
    if (followed > 0) camera_follow(cam, sum / float(followed));
    if (followed > 1) {
      const Bounds box = skeleton_bounds(shown);
      const glm::vec3 centre = 0.5f * (box.min + box.max);
      const glm::vec3 to_far(
          std::max(std::abs(box.min.x - cam.target.x), std::abs(box.max.x - cam.target.x)),
          0.5f * (box.max.y - box.min.y) + std::abs(centre.y - cam.target.y),
          std::max(std::abs(box.min.z - cam.target.z), std::abs(box.max.z - cam.target.z)));
      OrbitCamera fit = cam;
      Bounds around;
      bounds_add(around, cam.target - to_far);
      bounds_add(around, cam.target + to_far);
      camera_frame(fit, around, aspect);
      cam.distance = std::max(cam.distance, fit.distance);
      cam.far_plane = std::max(cam.far_plane, fit.far_plane);
    }
  }
  if (in.orbit_dx_px != 0 || in.orbit_dy_px != 0) camera_orbit(cam, in.orbit_dx_px, in.orbit_dy_px);
  if (in.pan_dx_px != 0 || in.pan_dy_px != 0)
    camera_pan(cam, in.pan_dx_px, in.pan_dy_px, float(request.height_px));
  if (in.zoom_steps != 0) camera_zoom(cam, in.zoom_steps);
  keep_eye_above_floor(cam);
}

}  // namespace manimo::render
