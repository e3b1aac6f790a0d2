#include "render/ground.h"

#include <algorithm>
#include <cmath>
#include <glm/gtc/type_ptr.hpp>
#include <vector>

#include "render/gl_program.h"

namespace manimo::render {

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr int kDiscSides = 32;

// The grid's coordinates in cells and the polygon's unit coordinates are linear in the
// plane's xz, so they are interpolated exactly and the fragment shader divides by neither.
// The grid's square (a_vertex.xy around the unit circle, scaled by u_extent) and the ring
// around the circle out to u_far_radius (a_vertex.z = 1), past the far plane: the ring's
// inner rim lies inside the square, so the two leave no gap.
const char* const kGridVertex = R"(#version 330 core
layout(location = 0) in vec3 a_vertex;  // xz around the unit circle, outer rim (0 or 1)
uniform mat4 u_view_proj;
uniform vec2 u_center;
uniform float u_extent;
uniform float u_far_radius;
uniform float u_y;
uniform float u_cell;
out vec2 v_cells;
out vec2 v_unit;
void main() {
  float radius = a_vertex.z > 0.5 ? u_far_radius : u_extent;
  vec2 xz = u_center + a_vertex.xy * radius;
  v_cells = xz / u_cell;
  v_unit = a_vertex.xy;
  gl_Position = u_view_proj * vec4(xz.x, u_y, xz.y, 1.0);
}
)";

// The background colour: the ring beyond the grid's fade and the rows above the ground.
const char* const kBackgroundFragment = R"(#version 330 core
uniform vec3 u_background;
out vec4 o_color;
void main() { o_color = vec4(u_background, 1.0); }
)";

// The view's rows from u_bottom (y in [-1, 1]) to its top.
const char* const kSkyVertex = R"(#version 330 core
layout(location = 0) in vec2 a_corner;  // [-1, 1]^2
uniform float u_bottom;
void main() { gl_Position = vec4(a_corner.x, mix(u_bottom, 1.0, a_corner.y * 0.5 + 0.5), 0.0, 1.0); }
)";

// Run for every ground pixel of every frame the view is drawn: on a software rasteriser
// its cost is the view's, so it keeps to one reciprocal and no square root.
const char* const kGridFragment = R"(#version 330 core
in vec2 v_cells;
in vec2 v_unit;
uniform vec3 u_ground;
uniform vec3 u_minor;
uniform vec3 u_major;
uniform vec3 u_background;
out vec4 o_color;
void main() {
  // Distances to the nearest lines in pixels; major lines are every 5th minor line. The
  // nearer of two, min(a / fx, b / fy) for cell sizes fx, fy in pixels, is
  // min(a fy, b fx) / (fx fy): one reciprocal for both kinds of line.
  vec2 f = max(fwidth(v_cells), vec2(1e-6));
  float per_px2 = 1.0 / (f.x * f.y);
  vec2 minor = abs(v_cells - round(v_cells));
  vec2 major_cells = v_cells * 0.2;
  vec2 major = abs(major_cells - round(major_cells));
  float minor_px = min(minor.x * f.y, minor.y * f.x) * per_px2;
  float major_px = min(major.x * f.y, major.y * f.x) * (5.0 * per_px2);
  vec3 c = mix(u_ground, u_minor, max(1.0 - minor_px, 0.0));  // the distances are >= 0
  c = mix(c, u_major, max(1.0 - major_px, 0.0));
  float fade = smoothstep(0.1225, 1.0, dot(v_unit, v_unit));  // squared: no sqrt
  o_color = vec4(mix(c, u_background, fade), 1.0);
}
)";

const char* const kBlobVertex = R"(#version 330 core
layout(location = 0) in vec2 a_corner;  // [-1, 1]^2
layout(location = 1) in vec4 a_blob;    // x, z, radius, strength
uniform mat4 u_view_proj;
uniform float u_y;
out vec2 v_uv;
out float v_strength;
void main() {
  v_uv = a_corner;
  v_strength = a_blob.w;
  vec2 xz = a_blob.xy + a_corner * a_blob.z;
  gl_Position = u_view_proj * vec4(xz.x, u_y, xz.y, 1.0);
}
)";

const char* const kBlobFragment = R"(#version 330 core
in vec2 v_uv;
in float v_strength;
out vec4 o_color;
void main() {
  float d = length(v_uv);
  float falloff = 1.0 - smoothstep(0.0, 1.0, d);
  o_color = vec4(0.0, 0.0, 0.0, v_strength * falloff * falloff);
}
)";

// The blobs' bounding rectangle on the ground, so the resolve touches only shadowed pixels.
const char* const kDarkenVertex = R"(#version 330 core
layout(location = 0) in vec2 a_xz;  // [-1, 1]^2
uniform mat4 u_view_proj;
uniform vec4 u_rect;  // min x, min z, max x, max z
uniform float u_y;
void main() {
  vec2 xz = mix(u_rect.xy, u_rect.zw, a_xz * 0.5 + 0.5);
  gl_Position = u_view_proj * vec4(xz.x, u_y, xz.y, 1.0);
}
)";

// With blending (ZERO, ONE_MINUS_DST_ALPHA) for colour and (ONE, ZERO) for alpha this
// leaves colour * (1 - shadow) and alpha 1.
const char* const kDarkenFragment = R"(#version 330 core
out vec4 o_color;
void main() { o_color = vec4(0.0, 0.0, 0.0, 1.0); }
)";

PlaneUniforms plane_uniforms(GLuint program) {
  PlaneUniforms u;
  u.view_proj = glGetUniformLocation(program, "u_view_proj");
  u.center = glGetUniformLocation(program, "u_center");
  u.extent = glGetUniformLocation(program, "u_extent");
  u.far_radius = glGetUniformLocation(program, "u_far_radius");
  u.y = glGetUniformLocation(program, "u_y");
  u.cell = glGetUniformLocation(program, "u_cell");
  return u;
}
}  // namespace

float grid_cell_for_scale(float scale) {
  const float target = std::max(scale, 1e-3f) / 4.0f;
  const float power = std::pow(10.0f, std::floor(std::log10(target)));
  float best = power;
  for (float m : {1.0f, 2.0f, 5.0f, 10.0f})
    if (std::abs(std::log(m * power / target)) < std::abs(std::log(best / target)))
      best = m * power;
  return best;
}

Status ground_renderer_create(GroundRenderer& g) {
  Result<GLuint> grid = gl_program_build("ground grid", kGridVertex, kGridFragment);
  if (!grid) return Error{grid.error()};
  Result<GLuint> blob = gl_program_build("ground shadow", kBlobVertex, kBlobFragment);
  if (!blob) return Error{blob.error()};
  Result<GLuint> darken = gl_program_build("shadow resolve", kDarkenVertex, kDarkenFragment);
  if (!darken) return Error{darken.error()};
  Result<GLuint> ring = gl_program_build("ground ring", kGridVertex, kBackgroundFragment);
  if (!ring) return Error{ring.error()};
  Result<GLuint> sky = gl_program_build("sky", kSkyVertex, kBackgroundFragment);
  if (!sky) return Error{sky.error()};
  g.grid_program = *grid;
  g.blob_program = *blob;
  g.darken_program = *darken;
  g.ring_program = *ring;
  g.sky_program = *sky;
  g.grid_plane = plane_uniforms(g.grid_program);
  g.ring_plane = plane_uniforms(g.ring_program);
  g.grid_ground = glGetUniformLocation(g.grid_program, "u_ground");
  g.grid_minor = glGetUniformLocation(g.grid_program, "u_minor");
  g.grid_major = glGetUniformLocation(g.grid_program, "u_major");
  g.grid_background = glGetUniformLocation(g.grid_program, "u_background");
  g.ring_background = glGetUniformLocation(g.ring_program, "u_background");
  g.sky_bottom = glGetUniformLocation(g.sky_program, "u_bottom");
  g.sky_background = glGetUniformLocation(g.sky_program, "u_background");
  g.blob_view_proj = glGetUniformLocation(g.blob_program, "u_view_proj");
  g.blob_y = glGetUniformLocation(g.blob_program, "u_y");
  g.darken_view_proj = glGetUniformLocation(g.darken_program, "u_view_proj");
  g.darken_rect = glGetUniformLocation(g.darken_program, "u_rect");
  g.darken_y = glGetUniformLocation(g.darken_program, "u_y");

  const float quad[] = {-1, -1, 1, -1, 1, 1, -1, -1, 1, 1, -1, 1};
  glGenBuffers(1, &g.quad_vbo);
  glBindBuffer(GL_ARRAY_BUFFER, g.quad_vbo);
  glBufferData(GL_ARRAY_BUFFER, sizeof quad, quad, GL_STATIC_DRAW);
  glGenVertexArrays(1, &g.quad_vao);
  glBindVertexArray(g.quad_vao);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 2 * sizeof(float), nullptr);

  glGenBuffers(1, &g.blob_vbo);
  glGenVertexArrays(1, &g.blob_vao);
  glBindVertexArray(g.blob_vao);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 2 * sizeof(float),
                        nullptr);  // quad_vbo still bound
  glBindBuffer(GL_ARRAY_BUFFER, g.blob_vbo);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, sizeof(BlobInstance), nullptr);
  glVertexAttribDivisor(1, 1);

  // The grid: the square around the polygon whose inscribed circle has radius 1, which
  // covers every point the fade leaves short of the background (the squared-distance fade
  // reaches 1 at radius 1; past it the grid's shader gives the background). Two triangles,
  // not a fan of the polygon: a software rasteriser pays for every edge crossing the view
  // (the blocks along it are rasterised once for each side). Then the ring around the
  // polygon, as a strip from its rim to the outer rim: plain background over the square's
  // corners and beyond.
  const double outer = 1.0 / std::cos(kPi / kDiscSides);
  const float q = float(outer);
  std::vector<float> disc{-q, -q, 0.0f, q, -q, 0.0f, q,  q, 0.0f,
                          -q, -q, 0.0f, q, q,  0.0f, -q, q, 0.0f};
  g.disc_vertex_count = GLsizei(disc.size() / 3);
  for (int i = 0; i <= kDiscSides; ++i) {
    const double a = 2.0 * kPi * i / kDiscSides;
    const float x = float(outer * std::cos(a)), z = float(outer * std::sin(a));
    disc.insert(disc.end(), {x, z, 0.0f, x, z, 1.0f});
  }
  g.ring_vertex_count = GLsizei(disc.size() / 3) - g.disc_vertex_count;
  glGenBuffers(1, &g.disc_vbo);
  glBindBuffer(GL_ARRAY_BUFFER, g.disc_vbo);
  glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(disc.size() * sizeof(float)), disc.data(),
               GL_STATIC_DRAW);
  glGenVertexArrays(1, &g.disc_vao);
  glBindVertexArray(g.disc_vao);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 3 * sizeof(float), nullptr);

  glBindVertexArray(0);
  return ok_status();
}

void ground_renderer_destroy(GroundRenderer& g) {
  const GLuint vaos[] = {g.quad_vao, g.blob_vao, g.disc_vao};
  const GLuint buffers[] = {g.quad_vbo, g.blob_vbo, g.disc_vbo};
  glDeleteVertexArrays(3, vaos);
  glDeleteBuffers(3, buffers);
  for (GLuint p : {g.grid_program, g.blob_program, g.darken_program, g.ring_program, g.sky_program})
    if (p) glDeleteProgram(p);
  g = GroundRenderer{};
}

void ground_draw_grid(GroundRenderer& g, const glm::mat4& view_proj, glm::vec2 center, float extent,
                      float far_radius, float ground_y, float cell, const GroundStyle& style) {
  const auto set_plane = [&](const PlaneUniforms& u) {
    glUniformMatrix4fv(u.view_proj, 1, GL_FALSE, glm::value_ptr(view_proj));
    glUniform2f(u.center, center.x, center.y);
    glUniform1f(u.extent, extent);
    glUniform1f(u.far_radius, far_radius);
    glUniform1f(u.y, ground_y);
    glUniform1f(u.cell, cell);
  };
  glUseProgram(g.grid_program);
  set_plane(g.grid_plane);
  glUniform3fv(g.grid_ground, 1, glm::value_ptr(style.ground));
  glUniform3fv(g.grid_minor, 1, glm::value_ptr(style.minor_line));
  glUniform3fv(g.grid_major, 1, glm::value_ptr(style.major_line));
  glUniform3fv(g.grid_background, 1, glm::value_ptr(style.background));
  glDisable(GL_DEPTH_TEST);  // drawn first, writing no depth: a test would only read memory
  glBindVertexArray(g.disc_vao);
  glDrawArrays(GL_TRIANGLES, 0, g.disc_vertex_count);
  glUseProgram(g.ring_program);
  set_plane(g.ring_plane);
  glUniform3fv(g.ring_background, 1, glm::value_ptr(style.background));
  glDrawArrays(GL_TRIANGLE_STRIP, g.disc_vertex_count, g.ring_vertex_count);
  glBindVertexArray(0);
  glEnable(GL_DEPTH_TEST);
}

void ground_draw_sky(GroundRenderer& g, float bottom_row, const GroundStyle& style) {
  if (bottom_row >= 1.0f) return;
  glUseProgram(g.sky_program);
  glUniform1f(g.sky_bottom, std::max(bottom_row, -1.0f));
  glUniform3fv(g.sky_background, 1, glm::value_ptr(style.background));
  glDisable(GL_DEPTH_TEST);
  glBindVertexArray(g.quad_vao);
  glDrawArrays(GL_TRIANGLES, 0, 6);
  glBindVertexArray(0);
  glEnable(GL_DEPTH_TEST);
}

float ground_far_row(const glm::vec3& forward, const glm::vec3& right, const glm::vec3& up,
                     float eye_height, float far_plane) {
  // The pixel at the view's (x, y) in [-1, 1] looks along F + x R + y U (F the unit forward,
  // R and U along the view's edges, both at right angles to F), so a point at view depth s
  // on it is eye + s (F + x R + y U). It meets the ground at s = h / -ray.y, beyond the far
  // plane once ray.y > -h / far, for every x when F.y + y U.y - |R.y| > -h / far.
  if (up.y <= 1e-6f) return 1.0f;
  return (std::abs(right.y) - forward.y - eye_height / far_plane) / up.y;
}

std::vector<glm::vec4> shadow_rects(const std::vector<BlobInstance>& blobs) {
  std::vector<glm::vec4> rects;
  auto overlap = [](const glm::vec4& a, const glm::vec4& b) {
    return a.x < b.z && b.x < a.z && a.y < b.w && b.y < a.w;
  };
  for (const BlobInstance& b : blobs) {
    glm::vec4 r{b.x - b.radius, b.z - b.radius, b.x + b.radius, b.z + b.radius};
    // Swallow every rectangle it overlaps, again after each growth.
    for (size_t i = 0; i < rects.size();) {
      if (!overlap(r, rects[i])) {
        ++i;
        continue;
      }
      r = {std::min(r.x, rects[i].x), std::min(r.y, rects[i].y), std::max(r.z, rects[i].z),
           std::max(r.w, rects[i].w)};
      rects.erase(rects.begin() + std::ptrdiff_t(i));
      i = 0;
    }
    rects.push_back(r);
  }
  return rects;
}

void ground_draw_shadows(GroundRenderer& g, const glm::mat4& view_proj, float ground_y,
                         const std::vector<BlobInstance>& blobs) {
  glDisable(GL_DEPTH_TEST);
  if (!blobs.empty()) {
    const std::vector<glm::vec4> rects = shadow_rects(blobs);
    glUseProgram(g.darken_program);
    glUniformMatrix4fv(g.darken_view_proj, 1, GL_FALSE, glm::value_ptr(view_proj));
    glUniform1f(g.darken_y, ground_y);
    glBindVertexArray(g.quad_vao);
    // Zero the alpha under the shadows' rectangles only: the room the blobs accumulate in.
    glEnable(GL_BLEND);
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_TRUE);
    glBlendFuncSeparate(GL_ZERO, GL_ONE, GL_ZERO, GL_ZERO);
    for (const glm::vec4& rect : rects) {
      glUniform4fv(g.darken_rect, 1, glm::value_ptr(rect));
      glDrawArrays(GL_TRIANGLES, 0, 6);
    }

    glBindBuffer(GL_ARRAY_BUFFER, g.blob_vbo);
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(blobs.size() * sizeof(BlobInstance)), blobs.data(),
                 GL_STREAM_DRAW);
    glUseProgram(g.blob_program);
    glUniformMatrix4fv(g.blob_view_proj, 1, GL_FALSE, glm::value_ptr(view_proj));
    glUniform1f(g.blob_y, ground_y);
    glBlendEquation(GL_MAX);
    glBindVertexArray(g.blob_vao);
    glDrawArraysInstanced(GL_TRIANGLES, 0, 6, GLsizei(blobs.size()));
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glBlendEquation(GL_FUNC_ADD);

    glUseProgram(g.darken_program);
    glBlendFuncSeparate(GL_ZERO, GL_ONE_MINUS_DST_ALPHA, GL_ONE, GL_ZERO);  // alpha back to 1
    glBindVertexArray(g.quad_vao);
    for (const glm::vec4& rect : rects) {
      glUniform4fv(g.darken_rect, 1, glm::value_ptr(rect));
      glDrawArrays(GL_TRIANGLES, 0, 6);
    }
    glBindVertexArray(0);
    glDisable(GL_BLEND);
  }
  glEnable(GL_DEPTH_TEST);
}

}  // namespace manimo::render
