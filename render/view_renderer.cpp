#include "render/view_renderer.h"

#include <algorithm>
#include <cstdint>

namespace manimo::render {

namespace {
std::uint64_t mix(std::uint64_t h, const void* data, size_t n) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (size_t i = 0; i < n; ++i) h = (h ^ p[i]) * 0x100000001b3ull;  // FNV-1a
  return h;
}
template <class T>
std::uint64_t mix_value(std::uint64_t h, const T& v) {
  return mix(h, &v, sizeof v);
}
}  // namespace

std::uint64_t view_request_key(const ViewRequest& r, const OrbitCamera& cam, const Viewport& vp) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  h = mix_value(h, vp.width_px);
  h = mix_value(h, vp.height_px);
  h = mix_value(h, r.show_ground);
  h = mix_value(h, cam.target);
  h = mix_value(h, cam.yaw_rad);
  h = mix_value(h, cam.pitch_rad);
  h = mix_value(h, cam.distance);
  h = mix_value(h, cam.far_plane);
  h = mix_value(h, cam.fov_y_rad);
  for (const SkeletonPose& s : r.skeletons) {
    h = mix(h, s.joint_positions.data(), s.joint_positions.size() * sizeof(Eigen::Vector3d));
    h = mix(h, s.end_sites.data(), s.end_sites.size() * sizeof(Eigen::Vector3d));
    h = mix(h, s.parents.data(), s.parents.size() * sizeof(int));
    h = mix_value(h, s.color);
    h = mix_value(h, s.ghost);
  }
  h = mix_value(h, r.skeletons.size());
  for (const Trail& t : r.trails) {
    h = mix(h, t.points.data(), t.points.size() * sizeof(Eigen::Vector3d));
    h = mix_value(h, t.color);
  }
  h = mix_value(h, r.trails.size());
  return h;
}

Status view_renderer_create(ViewRenderer& v, int width_px, int height_px) {
  if (Status s = viewport_create(v.viewport, width_px, height_px); !s) return s;
  if (Status s = skeleton_renderer_create(v.skeletons); !s) return s;
  if (Status s = ground_renderer_create(v.ground); !s) return s;
  if (Status s = trail_renderer_create(v.trails); !s) return s;
  return ok_status();
}

void view_renderer_destroy(ViewRenderer& v) {
  trail_renderer_destroy(v.trails);
  ground_renderer_destroy(v.ground);
  skeleton_renderer_destroy(v.skeletons);
  viewport_destroy(v.viewport);
}

bool view_renderer_draw(ViewRenderer& v, const ViewRequest& request) {
  if (request.width_px <= 0 || request.height_px <= 0) return false;
  viewport_resize(v.viewport, request.width_px, request.height_px);

  if (!v.camera_framed && !request.skeletons.empty()) {
    ViewRequest first;
    first.width_px = request.width_px;
    first.height_px = request.height_px;
    first.camera.reset_requested = true;
    first.skeletons = request.skeletons;
    camera_apply(v.camera, first);
    v.camera_framed = true;
  }
  camera_apply(v.camera, request);
  // An unchanged scene seen from an unchanged camera (paused playback, idle editor) is
  // not drawn again: the texture still holds it.
  const std::uint64_t key = view_request_key(request, v.camera, v.viewport);
  if (key == v.last_drawn_key) return false;
  v.last_drawn_key = key;

  float scale = 0;
  for (const SkeletonPose& s : request.skeletons) scale = std::max(scale, character_scale(s));
  if (scale <= 1) scale = 170;  // no skeleton: size the grid for a person in cm

  v.bones.clear();
  v.joints.clear();
  v.ghost_bones.clear();
  v.ghost_joints.clear();
  v.blobs.clear();
  for (const SkeletonPose& s : request.skeletons) {
    if (s.ghost) {
      append_skeleton_instances(s, scale, v.ghost_bones, v.ghost_joints);
    } else {
      append_skeleton_instances(s, scale, v.bones, v.joints);
      if (request.show_ground) append_shadow_blobs(s, scale, v.ground_y, v.blobs);
    }
  }

  const float aspect = float(v.viewport.width_px) / float(v.viewport.height_px);
  const glm::mat4 view_proj = camera_projection(v.camera, aspect) * camera_view(v.camera);
  const glm::vec3 eye = camera_eye(v.camera);

  viewport_bind(v.viewport);
  glDisable(GL_SCISSOR_TEST);
  glDepthMask(GL_TRUE);
  glClearColor(v.style.background.r, v.style.background.g, v.style.background.b, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDisable(GL_BLEND);
  glEnable(GL_CULL_FACE);
  glCullFace(GL_BACK);

  if (request.show_ground) {
    glDisable(GL_CULL_FACE);  // the plane is visible from below too
    glDepthMask(GL_FALSE);    // nothing is drawn below the ground, so it needs no depth
    const float extent = std::max(12.0f * scale, v.camera.distance * 3.0f);
    ground_draw_grid(v.ground, view_proj, {v.camera.target.x, v.camera.target.z}, extent,
                     v.ground_y, grid_cell_for_scale(scale), v.style);
    glDepthMask(GL_TRUE);
  }
  if (!v.blobs.empty()) ground_draw_shadows(v.ground, view_proj, v.ground_y, v.blobs);
  glEnable(GL_CULL_FACE);

  skeleton_renderer_draw(v.skeletons, view_proj, eye, v.bones, v.joints);
  trail_renderer_draw(v.trails, view_proj, request.trails);

  if (!v.ghost_bones.empty() || !v.ghost_joints.empty()) {
    glEnable(GL_BLEND);
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);  // keep alpha 1
    glDepthMask(GL_FALSE);
    skeleton_renderer_draw(v.skeletons, view_proj, eye, v.ghost_bones, v.ghost_joints);
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);
  }
  glDisable(GL_CULL_FACE);
  glDisable(GL_DEPTH_TEST);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  return true;
}

ViewportImage view_renderer_image(const ViewRenderer& v) {
  ViewportImage img = viewport_image(v.viewport);
  if (v.viewport.width_px > 0 && v.viewport.height_px > 0) {
    const float aspect = float(v.viewport.width_px) / float(v.viewport.height_px);
    const glm::mat4 view_proj = camera_projection(v.camera, aspect) * camera_view(v.camera);
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) img.view_projection[4 * c + r] = view_proj[c][r];
    img.has_camera = true;
  }
  return img;
}

}  // namespace manimo::render
