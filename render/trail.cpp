#include "render/trail.h"

#include <glm/gtc/type_ptr.hpp>

#include "render/gl_program.h"

namespace manimo::render {

namespace {
const char* const kVertex = R"(#version 330 core
layout(location = 0) in vec3 a_pos;
layout(location = 1) in vec4 a_color;
uniform mat4 u_view_proj;
out vec4 v_color;
void main() {
  v_color = a_color;
  gl_Position = u_view_proj * vec4(a_pos, 1.0);
}
)";
const char* const kFragment = R"(#version 330 core
in vec4 v_color;
out vec4 o_color;
void main() { o_color = v_color; }
)";
}  // namespace

int append_trail_vertices(const Trail& trail, std::vector<TrailVertex>& out) {
  if (trail.points.size() < 2) return 0;
  for (const Eigen::Vector3d& p : trail.points)
    out.push_back({float(p.x()), float(p.y()), float(p.z()), trail.color.r, trail.color.g,
                   trail.color.b, trail.color.a});
  return int(trail.points.size());
}

Status trail_renderer_create(TrailRenderer& t) {
  Result<GLuint> program = gl_program_build("trail", kVertex, kFragment);
  if (!program) return Error{program.error()};
  t.program = *program;
  t.u_view_proj = glGetUniformLocation(t.program, "u_view_proj");
  glGenVertexArrays(1, &t.vao);
  glGenBuffers(1, &t.vbo);
  glBindVertexArray(t.vao);
  glBindBuffer(GL_ARRAY_BUFFER, t.vbo);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(TrailVertex), nullptr);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, sizeof(TrailVertex),
                        reinterpret_cast<void*>(offsetof(TrailVertex, r)));
  glBindVertexArray(0);
  return ok_status();
}

void trail_renderer_destroy(TrailRenderer& t) {
  if (t.vao) glDeleteVertexArrays(1, &t.vao);
  if (t.vbo) glDeleteBuffers(1, &t.vbo);
  if (t.program) glDeleteProgram(t.program);
  t = TrailRenderer{};
}

void trail_renderer_set(TrailRenderer& t, const std::vector<Trail>& trails) {
  t.vertices.clear();
  t.counts.clear();
  for (const Trail& trail : trails) t.counts.push_back(append_trail_vertices(trail, t.vertices));
  if (t.vertices.empty()) return;
  glBindBuffer(GL_ARRAY_BUFFER, t.vbo);
  glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(t.vertices.size() * sizeof(TrailVertex)),
               t.vertices.data(), GL_STREAM_DRAW);
}

void trail_renderer_draw(const TrailRenderer& t, const glm::mat4& view_proj) {
  if (t.vertices.empty()) return;
  glUseProgram(t.program);
  glUniformMatrix4fv(t.u_view_proj, 1, GL_FALSE, glm::value_ptr(view_proj));
  glEnable(GL_BLEND);
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);  // keep alpha 1
  glDepthMask(GL_FALSE);
  glBindVertexArray(t.vao);
  GLint first = 0;
  for (int count : t.counts) {
    if (count >= 2) glDrawArrays(GL_LINE_STRIP, first, count);
    first += count;
  }
  glBindVertexArray(0);
  glDepthMask(GL_TRUE);
  glDisable(GL_BLEND);
}

}  // namespace manimo::render
