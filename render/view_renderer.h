// The whole 3D view: camera, ground, shadows, skeletons, trails, ghosts, drawn from one
// ViewRequest into the offscreen viewport. This is what app/ calls once per frame.
#pragma once
#include <cstdint>
#include <vector>

#include "core/base/result.h"
#include "render/camera.h"
#include "render/ground.h"
#include "render/instances.h"
#include "render/scene/scene.h"
#include "render/skeleton_renderer.h"
#include "render/trail.h"
#include "render/viewport.h"

namespace manimo::render {

// Valid between view_renderer_create (succeeded) and view_renderer_destroy. The scratch
// vectors are reused every frame so drawing allocates nothing once warmed up.
struct ViewRenderer {
  Viewport viewport;
  SkeletonRenderer skeletons;
  GroundRenderer ground;
  TrailRenderer trails;
  GroundStyle style;
  OrbitCamera camera;
  float ground_y = 0;          // the floor plane (the Bandai clips stand on y = 0)
  bool camera_framed = false;  // the first request with skeletons frames the camera
  std::vector<MeshInstance> bones, joints, ghost_bones, ghost_joints;
  std::vector<BlobInstance> blobs;
  std::uint64_t last_drawn_key = 0;  // view_request_key of what the texture holds
};

// Identifies what a frame would draw (the scene, the camera after its input, the size);
// equal keys mean an identical image.
std::uint64_t view_request_key(const ViewRequest& request, const OrbitCamera& camera,
                               const Viewport& viewport);

Status view_renderer_create(ViewRenderer& v, int width_px, int height_px);
void view_renderer_destroy(ViewRenderer& v);

// Applies the request's camera input, resizes the viewport to the requested size and
// renders the scene into it, unless the texture already shows exactly that. Returns true
// when it rendered (the texture's pixels may have changed), so the ui compositor can leave
// the view's part of the window alone otherwise. Leaves the default framebuffer bound.
bool view_renderer_draw(ViewRenderer& v, const ViewRequest& request);

ViewportImage view_renderer_image(const ViewRenderer& v);

}  // namespace manimo::render
