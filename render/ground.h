// The ground: an anti-aliased grid that fades into the background, and soft shadows.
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

// Valid between ground_renderer_create (succeeded) and ground_renderer_destroy.
struct GroundRenderer {
  GLuint grid_program = 0, blob_program = 0, darken_program = 0;
  GLint grid_view_proj = -1, grid_center = -1, grid_extent = -1, grid_y = -1, grid_cell = -1;
  GLint grid_ground = -1, grid_minor = -1, grid_major = -1, grid_background = -1;
  GLint blob_view_proj = -1, blob_y = -1;
  GLint darken_view_proj = -1, darken_rect = -1, darken_y = -1;
  GLuint quad_vao = 0, quad_vbo = 0;  // unit square in xz, also the blob corners
  GLuint blob_vao = 0, blob_vbo = 0;
  GLuint disc_vao = 0, disc_vbo = 0;  // the grid's polygon around the unit circle in xz
  GLsizei disc_vertex_count = 0;
};

Status ground_renderer_create(GroundRenderer& g);
void ground_renderer_destroy(GroundRenderer& g);

// Draws the grid plane y = ground_y around `center` (xz) out to `extent` (opaque, no
// depth test or writes: it is drawn first and the skeletons are above it). Beyond `extent`
// the grid has faded into the background, which is what the cleared view already holds, so
// only a polygon around that circle is shaded.
void ground_draw_grid(GroundRenderer& g, const glm::mat4& view_proj, glm::vec2 center, float extent,
                      float ground_y, float cell, const GroundStyle& style);
// Zeroes alpha under the blobs' rectangle, accumulates the blobs into it, then darkens the
// colour by it and restores alpha to 1, so the view stays opaque for the ui's image.
void ground_draw_shadows(GroundRenderer& g, const glm::mat4& view_proj, float ground_y,
                         const std::vector<BlobInstance>& blobs);

// A "nice" grid spacing (1, 2 or 5 times a power of ten) close to a quarter of `scale`.
float grid_cell_for_scale(float scale);

}  // namespace manimo::render
