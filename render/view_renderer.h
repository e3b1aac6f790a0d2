// The whole 3D view: camera, ground, shadows, skeletons, trails, ghosts, drawn from one
// ViewRequest, either into the offscreen viewport (shown by the ui as a texture) or
// straight into whatever framebuffer is bound (the window, from an ImGui draw callback),
// which spares a software rasteriser one textured pass over the view's pixels. app/ calls
// view_renderer_update once per frame, then view_renderer_render where the view is drawn.
#pragma once
#include <cstdint>
#include <vector>

#include "core/base/result.h"
#include "render/camera.h"
#include "render/dirty_rects.h"
#include "render/ground.h"
#include "render/instances.h"
#include "render/scene/scene.h"
#include "render/skeleton_renderer.h"
#include "render/trail.h"
#include "render/viewport.h"

namespace manimo::render {

constexpr int kMaxDepthRects = 3;

// Valid between view_renderer_create (succeeded) and view_renderer_destroy. The scratch
// vectors are reused every frame so drawing allocates nothing once warmed up.
struct ViewRenderer {
  Viewport viewport;                // used by view_renderer_draw only
  int width_px = 0, height_px = 0;  // the view's size, as last requested
  SkeletonRenderer skeletons;
  GroundRenderer ground;
  TrailRenderer trails;
  GroundStyle style;
  OrbitCamera camera;
  float ground_y = 0;          // the floor plane (the Bandai clips stand on y = 0)
  bool camera_framed = false;  // the first request with skeletons frames the camera
  std::vector<MeshInstance> bones, joints, ghost_bones, ghost_joints;
  std::vector<BlobInstance> blobs;
  // What view_renderer_render draws, as view_renderer_update last set it.
  glm::mat4 view_proj{1.0f};
  glm::vec3 eye{0.0f};
  bool show_ground = true;
  glm::vec2 grid_center{0.0f};
  float grid_extent = 1, grid_cell = 1, ring_radius = 1;
  float sky_row = -1;         // the sky's bottom row, y in [-1, 1]
  bool clear_colour = false;  // the ground and sky might not cover every pixel
  // Where depth-tested geometry can land (view pixels, y down): disjoint boxes, at most
  // kMaxDepthRects (each a scissored clear, a pass over its pixels on a software rasteriser).
  std::vector<DirtyRect> depth_rects_px;
  std::uint64_t last_key = 0;     // view_request_key of the last update
  std::uint64_t texture_key = 0;  // view_request_key of what the viewport texture holds
};

// Where view_renderer_render draws in the bound framebuffer, in GL window pixels (x right,
// y up from the bottom): the view's rectangle, and the part of it to touch.
struct ViewTarget {
  int x = 0, y = 0, width = 0, height = 0;
  int scissor_x = 0, scissor_y = 0, scissor_width = 0, scissor_height = 0;
};

// Identifies what a frame would draw (the scene, the camera after its input, the size);
// equal keys mean an identical image.
std::uint64_t view_request_key(const ViewRequest& request, const OrbitCamera& camera, int width_px,
                               int height_px);

// The pixels of a width_px x height_px view (y down) that anything inside the box [lo, hi]
// can cover, seen through view_proj: the bounds of its projected corners grown by two
// pixels, cut to the view; the whole view when a corner is not in front of the eye.
DirtyRect view_box_pixels(const glm::mat4& view_proj, const glm::vec3& lo, const glm::vec3& hi,
                          int width_px, int height_px);

Status view_renderer_create(ViewRenderer& v, int width_px, int height_px);
void view_renderer_destroy(ViewRenderer& v);

// Applies the request's camera input and makes the request what view_renderer_render
// draws, at the requested size. Returns true when that differs from the last update's (the
// view's pixels change), so the ui compositor can leave the view's part of the window alone
// otherwise. A request of no area changes nothing and returns false.
bool view_renderer_update(ViewRenderer& v, const ViewRequest& request);
// Draws the scene of the last update into the bound framebuffer at `target`, touching only
// its scissor box: every pixel of it painted (the ground, its ring and the sky cover it, no
// colour clear unless they may not; without the ground, a clear), depth cleared only where
// skeletons and trails can land (the framebuffer needs a depth buffer).
// Leaves depth test, culling, blending and the scissor test off, and the binding alone.
void view_renderer_render(ViewRenderer& v, const ViewTarget& target);
// view_renderer_update, then renders into the offscreen viewport texture unless it already
// shows exactly that. Returns update's answer. Leaves the default framebuffer bound.
bool view_renderer_draw(ViewRenderer& v, const ViewRequest& request);

ViewportImage view_renderer_image(const ViewRenderer& v);

}  // namespace manimo::render
