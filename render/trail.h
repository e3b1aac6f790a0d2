// Trails (root trajectory, wrist path) as 1-pixel line strips: a few hundred points each,
// one draw call per trail from one streamed vertex buffer. Lines rather than tubes because
// a software rasteriser pays per triangle, and a tube of 240 segments costs thousands.
#pragma once
#include <glad/gl.h>

#include <glm/glm.hpp>
#include <vector>

#include "core/base/result.h"
#include "render/scene/scene.h"

namespace manimo::render {

// Interleaved position (xyz) and colour (rgba) per vertex, as the line shader reads it.
struct TrailVertex {
  float x, y, z, r, g, b, a;
};

// Appends the trail's points as vertices; returns how many were appended.
int append_trail_vertices(const Trail& trail, std::vector<TrailVertex>& out);

// Valid between trail_renderer_create (succeeded) and trail_renderer_destroy.
struct TrailRenderer {
  GLuint program = 0, vao = 0, vbo = 0;
  GLint u_view_proj = -1;
  std::vector<TrailVertex> vertices;  // scratch, reused every frame
  std::vector<int> counts;            // vertices per trail
};

Status trail_renderer_create(TrailRenderer& t);
void trail_renderer_destroy(TrailRenderer& t);
// Makes `trails` what trail_renderer_draw draws and uploads their vertices (once a frame,
// however many times the frame is drawn).
void trail_renderer_set(TrailRenderer& t, const std::vector<Trail>& trails);
// Draws the trails last set, with depth testing against the scene but without writing depth.
void trail_renderer_draw(const TrailRenderer& t, const glm::mat4& view_proj);

}  // namespace manimo::render
