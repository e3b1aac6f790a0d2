// An orbit camera around a target point: orbit, pan, zoom, frame a bounding box, follow
// the root. Pure math on GLM (no GL calls), so it is tested without a window.
// World is Y up (as BVH files are), lengths in scene units (cm for the Bandai data).
#pragma once
#include <glm/glm.hpp>

#include "render/scene/scene.h"

namespace manimo::render {

// Valid when distance > 0, near_plane > 0 and |pitch_rad| < pi/2.
struct OrbitCamera {
  glm::vec3 target{0, 90, 0};  // the point the camera looks at and orbits around
  float yaw_rad = 0.6f;        // around +Y; 0 looks along -Z (camera on +Z side)
  float pitch_rad = 0.25f;     // elevation above the horizon, positive looks down
  float distance = 450;
  float fov_y_rad = 0.7854f;  // 45 degrees
  float near_plane = 1, far_plane = 20000;
  // Sensitivities: radians per pixel of drag, and distance factor per wheel step.
  float orbit_rad_per_px = 0.005f;  // 50 px of drag: about 14 degrees
  float zoom_factor_per_step = 0.88f;
};

// An axis-aligned box; empty until a point is added.
struct Bounds {
  glm::vec3 min{1e30f}, max{-1e30f};
  bool empty() const { return min.x > max.x; }
};
void bounds_add(Bounds& b, const glm::vec3& p);
Bounds skeleton_bounds(const std::vector<SkeletonPose>& skeletons);  // ghosts included

glm::vec3 camera_eye(const OrbitCamera& cam);
glm::mat4 camera_view(const OrbitCamera& cam);
glm::mat4 camera_projection(const OrbitCamera& cam, float aspect);

// Gestures (orbit and camera_apply keep the eye above the floor, y >= 1); pixel deltas are in
// window pixels with y down (as ImGui and GLFW report them).
void camera_orbit(OrbitCamera& cam, float dx_px, float dy_px);
// Moves the target so the point under the cursor follows it (exact at the target's depth).
void camera_pan(OrbitCamera& cam, float dx_px, float dy_px, float viewport_height_px);
void camera_zoom(OrbitCamera& cam, float steps);  // positive steps move closer
// Aims at the box centre and sets the distance so the whole box fits the view.
void camera_frame(OrbitCamera& cam, const Bounds& box, float aspect);
// Keeps the view direction and distance, moving the target horizontally onto `root`.
void camera_follow(OrbitCamera& cam, const glm::vec3& root);

// Turns the camera to look along an axis (ViewPreset in scene.h); keeps target and distance.
void camera_preset(OrbitCamera& cam, ViewPreset preset);

// Applies one frame's CameraInput (reset/frame use the skeletons' bounds). FollowRoot
// follows the mean of the non-ghost skeletons' follow joints and, with two or more of
// them (the side-by-side preview), moves back as far as needed to keep them all in view.
void camera_apply(OrbitCamera& cam, const ViewRequest& request);

}  // namespace manimo::render
