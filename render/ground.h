// The ground: an anti-aliased grid that fades into the background, and soft shadows. The
// grid, the ring of background around it out past the far plane and the sky above the
// ground's farthest row cover every pixel of the view, so it needs no colour clear (which a
// software rasteriser makes a pass of its own when scissored).
// Shadows are blobs accumulated with MAX into the framebuffer's alpha channel (zeroed under
// them first), then one pass over their bounding rectangle darkens the colour by it, so overlapping
// blobs never get darker than the darkest one (no blotches where many joints overlap).
#pragma once
#include <glad/gl.h>

#include <glm/glm.hpp>
#include <vector>

#include "core/base/result.h"
#include "render/instances.h"

namespace manimo::render {

// The view's palette for the background and ground (linear RGB).
struct GroundStyle {
  glm::vec3 background{0.155f, 0.165f, 0.185f};
  glm::vec3 ground{0.235f, 0.245f, 0.265f};
  glm::vec3 minor_line{0.32f, 0.33f, 0.35f};
  glm::vec3 major_line{0.42f, 0.43f, 0.46f};
};

// The uniforms of the plane's vertex shader, which the grid and the ring programs share.
struct PlaneUniforms {
  GLint view_proj = -1, center = -1, extent = -1, far_radius = -1, y = -1, cell = -1;
};

// Valid between ground_renderer_create (succeeded) and ground_renderer_destroy.
struct GroundRenderer {
  GLuint grid_program = 0, blob_program = 0, darken_program = 0, ring_program = 0, sky_program = 0;
  PlaneUniforms grid_plane, ring_plane;
  GLint grid_ground = -1, grid_minor = -1, grid_major = -1, grid_background = -1;
  GLint ring_background = -1;
  GLint sky_bottom = -1, sky_background = -1;
  GLint blob_view_proj = -1, blob_y = -1;
  GLint darken_view_proj = -1, darken_rect = -1, darken_y = -1;
  GLuint quad_vao = 0, quad_vbo = 0;  // unit square in xz, also the blob corners
  GLuint blob_vao = 0, blob_vbo = 0;
  GLuint disc_vao = 0, disc_vbo = 0;  // the grid's square around the unit circle, the ring
  GLsizei disc_vertex_count = 0, ring_vertex_count = 0;
};

Status ground_renderer_create(GroundRenderer& g);
void ground_renderer_destroy(GroundRenderer& g);

// Draws the grid plane y = ground_y around `center` (xz) out to `extent` (opaque, no
// depth test or writes: it is drawn first and the skeletons are above it). Beyond `extent`
// the grid has faded into the background, so only a square around that circle (two
// triangles) is shaded; the ring from a polygon around the circle out to `far_radius` (past
// the far plane, which clips it) is plain background, drawn over the square's corners.
void ground_draw_grid(GroundRenderer& g, const glm::mat4& view_proj, glm::vec2 center, float extent,
                      float far_radius, float ground_y, float cell, const GroundStyle& style);
// Fills the view's rows from `bottom_row` (y in [-1, 1]) to its top with the background (no
// depth test or writes).
void ground_draw_sky(GroundRenderer& g, float bottom_row, const GroundStyle& style);
// The view's row (y in [-1, 1]) above which no pixel sees the ground nearer than the far
// plane, for a camera `eye_height` above it looking along the unit `forward`, with `right`
// and `up` reaching the view's edges from its centre (1 when that cannot be told).
float ground_far_row(const glm::vec3& forward, const glm::vec3& right, const glm::vec3& up,
                     float eye_height, float far_plane);
// The rectangles (min x, min z, max x, max z) the blobs' squares fall in: overlapping squares
// share one, and the rectangles do not overlap (each is resolved once: a second pass would
// darken its pixels again), so two characters apart get one each, not one over both and the
// ground between them.
std::vector<glm::vec4> shadow_rects(const std::vector<BlobInstance>& blobs);
// Zeroes alpha under the blobs' rectangles, accumulates the blobs into them, then darkens
// the colour by it and restores alpha to 1, so the view stays opaque for the ui's image.
void ground_draw_shadows(GroundRenderer& g, const glm::mat4& view_proj, float ground_y,
                         const std::vector<BlobInstance>& blobs);

// A "nice" grid spacing (1, 2 or 5 times a power of ten) close to a quarter of `scale`.
float grid_cell_for_scale(float scale);

}  // namespace manimo::render
