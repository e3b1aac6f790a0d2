#include "render/view_renderer.h"

#include <algorithm>
#include <cmath>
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

std::uint64_t view_request_key(const ViewRequest& r, const OrbitCamera& cam, int width_px,
                               int height_px) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  h = mix_value(h, width_px);
  h = mix_value(h, height_px);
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

DirtyRect view_box_pixels(const glm::mat4& view_proj, const glm::vec3& lo, const glm::vec3& hi,
                          int width_px, int height_px) {
  const DirtyRect view{0, 0, float(width_px), float(height_px)};
  if (lo.x > hi.x || lo.y > hi.y || lo.z > hi.z) return {};
  DirtyRect r{1e30f, 1e30f, -1e30f, -1e30f};
  for (int i = 0; i < 8; ++i) {
    const glm::vec4 c =
        view_proj * glm::vec4(i & 1 ? hi.x : lo.x, i & 2 ? hi.y : lo.y, i & 4 ? hi.z : lo.z, 1);
    if (c.w <= 1e-6f) return view;
    const float x = (c.x / c.w * 0.5f + 0.5f) * float(width_px);
    const float y = (0.5f - c.y / c.w * 0.5f) * float(height_px);
    r.x0 = std::min(r.x0, x), r.y0 = std::min(r.y0, y);
    r.x1 = std::max(r.x1, x), r.y1 = std::max(r.y1, y);
  }
  const DirtyRect grown{std::floor(r.x0) - 2, std::floor(r.y0) - 2, std::ceil(r.x1) + 2,
                        std::ceil(r.y1) + 2};
  return rect_intersection(grown, view);
}

namespace {
// Grows [lo, hi] by the instances' spheres and tapered cylinders from `first` on.
void add_instances(const std::vector<MeshInstance>& list, size_t first, bool cylinders,
                   glm::vec3& lo, glm::vec3& hi) {
  for (size_t i = first; i < list.size(); ++i) {
    const MeshInstance& m = list[i];
    for (const float* p : {m.p0, m.p1}) {
      if (p == m.p1 && !cylinders) break;
      const glm::vec3 c(p[0], p[1], p[2]);
      lo = glm::min(lo, c - glm::vec3(p[3]));
      hi = glm::max(hi, c + glm::vec3(p[3]));
    }
  }
}
}  // namespace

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

bool view_renderer_update(ViewRenderer& v, const ViewRequest& request) {
  if (request.width_px <= 0 || request.height_px <= 0) return false;
  v.width_px = request.width_px;
  v.height_px = request.height_px;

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
  // the same picture: nothing to rebuild.
  const std::uint64_t key = view_request_key(request, v.camera, v.width_px, v.height_px);
  if (key == v.last_key) return false;
  v.last_key = key;

  float scale = 0;
  for (const SkeletonPose& s : request.skeletons) scale = std::max(scale, character_scale(s));
  if (scale <= 1) scale = 170;  // no skeleton: size the grid for a person in cm

  v.bones.clear();
  v.joints.clear();
  v.ghost_bones.clear();
  v.ghost_joints.clear();
  v.blobs.clear();
  const float aspect = float(v.width_px) / float(v.height_px);
  const glm::mat4 view = camera_view(v.camera);
  v.view_proj = camera_projection(v.camera, aspect) * view;
  // Only skeletons and trails test depth: it is reset where they can land, not everywhere,
  // each in its own box (two characters apart leave the ground between them alone).
  std::vector<DirtyRect> depth_rects;
  for (const SkeletonPose& s : request.skeletons) {
    std::vector<MeshInstance>& bones = s.ghost ? v.ghost_bones : v.bones;
    std::vector<MeshInstance>& joints = s.ghost ? v.ghost_joints : v.joints;
    const size_t first_bone = bones.size(), first_joint = joints.size();
    append_skeleton_instances(s, scale, bones, joints);
    if (!s.ghost && request.show_ground) append_shadow_blobs(s, scale, v.ground_y, v.blobs);
    glm::vec3 lo(1e30f), hi(-1e30f);
    add_instances(bones, first_bone, true, lo, hi);
    add_instances(joints, first_joint, false, lo, hi);
    depth_rects.push_back(view_box_pixels(v.view_proj, lo, hi, v.width_px, v.height_px));
  }
  trail_renderer_set(v.trails, request.trails);
  for (const Trail& t : request.trails) {
    glm::vec3 lo(1e30f), hi(-1e30f);
    for (const Eigen::Vector3d& p : t.points) {
      const glm::vec3 q(float(p.x()), float(p.y()), float(p.z()));
      lo = glm::min(lo, q), hi = glm::max(hi, q);
    }
    depth_rects.push_back(view_box_pixels(v.view_proj, lo, hi, v.width_px, v.height_px));
  }
  v.depth_rects_px = merge_dirty_rects(std::move(depth_rects), kMaxDepthRects);

  v.eye = camera_eye(v.camera);
  v.show_ground = request.show_ground;
  v.grid_center = {v.camera.target.x, v.camera.target.z};
  v.grid_extent = std::max(12.0f * scale, v.camera.distance * 3.0f);
  v.grid_cell = grid_cell_for_scale(scale);
  v.ring_radius = 2.0f * v.camera.far_plane + v.camera.distance;  // the eye's distance beyond
  // The view's rays from its axes (the rows of the view rotation) and frustum, as
  // glm::perspective makes it; the sky overlaps the ring by a few rows, both background, so
  // no rounding of where the far plane cuts the ring leaves a pixel undrawn.
  const float tan_half = std::tan(0.5f * v.camera.fov_y_rad);
  const glm::vec3 forward = -glm::vec3(view[0][2], view[1][2], view[2][2]);
  const glm::vec3 right =
      glm::vec3(view[0][0], view[1][0], view[2][0]) * (tan_half * std::max(aspect, 1e-3f));
  const glm::vec3 up = glm::vec3(view[0][1], view[1][1], view[2][1]) * tan_half;
  v.clear_colour = up.y <= 1e-3f;
  v.sky_row = ground_far_row(forward, right, up, v.eye.y - v.ground_y, v.camera.far_plane) -
              8.0f / float(v.height_px);
  return true;
}

void view_renderer_render(ViewRenderer& v, const ViewTarget& t) {
  if (t.width <= 0 || t.height <= 0 || t.scissor_width <= 0 || t.scissor_height <= 0) return;
  glViewport(t.x, t.y, t.width, t.height);
  glEnable(GL_SCISSOR_TEST);
  glScissor(t.scissor_x, t.scissor_y, t.scissor_width, t.scissor_height);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glDepthMask(GL_TRUE);
  glDisable(GL_BLEND);
  glBlendEquation(GL_FUNC_ADD);
  glDisable(GL_CULL_FACE);
  glClearColor(v.style.background.r, v.style.background.g, v.style.background.b, 1.0f);
  if (v.show_ground) {
    if (v.clear_colour) glClear(GL_COLOR_BUFFER_BIT);
    glDepthMask(GL_FALSE);  // nothing is drawn below the ground, so it needs no depth
    ground_draw_grid(v.ground, v.view_proj, v.grid_center, v.grid_extent, v.ring_radius, v.ground_y,
                     v.grid_cell, v.style);
    ground_draw_sky(v.ground, v.sky_row, v.style);
    glDepthMask(GL_TRUE);
    if (!v.blobs.empty()) ground_draw_shadows(v.ground, v.view_proj, v.ground_y, v.blobs);
    // The depth-tested part of the view, in the target's pixels (GL rows from the bottom).
    const float sx = float(t.width) / float(v.width_px), sy = float(t.height) / float(v.height_px);
    for (const DirtyRect& d : v.depth_rects_px) {
      const DirtyRect depth{float(t.x) + std::floor(d.x0 * sx),
                            float(t.y) + std::floor((float(v.height_px) - d.y1) * sy),
                            float(t.x) + std::ceil(d.x1 * sx),
                            float(t.y) + std::ceil((float(v.height_px) - d.y0) * sy)};
      const DirtyRect box = rect_intersection(
          depth, {float(t.scissor_x), float(t.scissor_y), float(t.scissor_x + t.scissor_width),
                  float(t.scissor_y + t.scissor_height)});
      if (rect_is_empty(box)) continue;
      glScissor(int(box.x0), int(box.y0), int(box.x1 - box.x0), int(box.y1 - box.y0));
      glClear(GL_DEPTH_BUFFER_BIT);
    }
    glScissor(t.scissor_x, t.scissor_y, t.scissor_width, t.scissor_height);
  } else {
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  }
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glEnable(GL_CULL_FACE);
  glCullFace(GL_BACK);

  skeleton_renderer_draw(v.skeletons, v.view_proj, v.eye, v.bones, v.joints);
  trail_renderer_draw(v.trails, v.view_proj);

  if (!v.ghost_bones.empty() || !v.ghost_joints.empty()) {
    glEnable(GL_BLEND);
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);  // keep alpha
    glDepthMask(GL_FALSE);
    skeleton_renderer_draw(v.skeletons, v.view_proj, v.eye, v.ghost_bones, v.ghost_joints);
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);
  }
  glDisable(GL_CULL_FACE);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_SCISSOR_TEST);
}

bool view_renderer_draw(ViewRenderer& v, const ViewRequest& request) {
  const bool changed = view_renderer_update(v, request);
  if (v.width_px <= 0 || v.height_px <= 0 || v.texture_key == v.last_key) return changed;
  viewport_resize(v.viewport, v.width_px, v.height_px);
  viewport_bind(v.viewport);
  ViewTarget whole;
  whole.width = whole.scissor_width = v.viewport.width_px;
  whole.height = whole.scissor_height = v.viewport.height_px;
  view_renderer_render(v, whole);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  v.texture_key = v.last_key;
  return changed;
}

ViewportImage view_renderer_image(const ViewRenderer& v) {
  ViewportImage img = viewport_image(v.viewport);
  if (v.width_px > 0 && v.height_px > 0) {
    img.width_px = v.width_px;  // the texture's size too once view_renderer_draw drew it
    img.height_px = v.height_px;
    const float aspect = float(v.width_px) / float(v.height_px);
    const glm::mat4 view_proj = camera_projection(v.camera, aspect) * camera_view(v.camera);
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) img.view_projection[4 * c + r] = view_proj[c][r];
    img.has_camera = true;
  }
  return img;
}

}  // namespace manimo::render
