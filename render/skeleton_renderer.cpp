#include "render/skeleton_renderer.h"

#include <cstddef>
#include <glm/gtc/type_ptr.hpp>

#include "render/gl_program.h"
#include "render/mesh.h"

namespace manimo::render {

namespace {
const char* const kVertexShader = R"(#version 330 core
layout(location = 0) in vec3 a_pos;    // unit mesh vertex
layout(location = 1) in vec4 a_p0;     // instance: centre or start xyz, radius
layout(location = 2) in vec4 a_p1;     // instance: end xyz, end radius (cylinders)
layout(location = 3) in vec4 a_color;
uniform mat4 u_view_proj;
uniform int u_cylinder;
out vec3 v_normal;
out vec3 v_world;
flat out vec4 v_color;  // one per instance: not interpolated per pixel
void main() {
  vec3 world;
  vec3 n;
  if (u_cylinder != 0) {
    vec3 axis = a_p1.xyz - a_p0.xyz;
    float len = length(axis);
    vec3 y = len > 1e-6 ? axis / len : vec3(0.0, 1.0, 0.0);
    vec3 ref = abs(y.y) < 0.99 ? vec3(0.0, 1.0, 0.0) : vec3(1.0, 0.0, 0.0);
    vec3 x = normalize(cross(ref, y));
    vec3 z = cross(x, y);
    float r = mix(a_p0.w, a_p1.w, a_pos.y);
    vec3 radial = x * a_pos.x + z * a_pos.z;
    world = a_p0.xyz + radial * r + y * (a_pos.y * len);
    n = radial + y * ((a_p0.w - a_p1.w) / max(len, 1e-6));  // the taper tilts the normal
  } else {
    world = a_p0.xyz + a_pos * a_p0.w;
    n = a_pos;
  }
  v_world = world;
  v_normal = n;
  v_color = a_color;
  gl_Position = u_view_proj * vec4(world, 1.0);
}
)";

const char* const kFragmentShader = R"(#version 330 core
in vec3 v_normal;
in vec3 v_world;
flat in vec4 v_color;
uniform vec3 u_eye;
uniform vec3 u_light_dir;  // towards the light, unit length
out vec4 o_color;
void main() {
  vec3 n = normalize(v_normal);
  vec3 v = normalize(u_eye - v_world);
  vec3 l = u_light_dir;
  float diffuse = max(dot(n, l), 0.0);
  float sky = 0.5 + 0.5 * n.y;  // hemisphere ambient: lighter from above
  // Powers by multiplication: a software rasteriser makes pow() an exp2 of a log2.
  float h = max(dot(n, normalize(l + v)), 0.0);
  float h2 = h * h, h8 = h2 * h2 * h2 * h2;
  float h32 = h8 * h8 * h8 * h8;
  float spec = h32 * h8 * 0.22;  // h^40
  float r = 1.0 - max(dot(n, v), 0.0);
  float rim = r * r * r * 0.12;
  vec3 c = v_color.rgb * (0.22 + 0.23 * sky + 0.62 * diffuse) + vec3(spec + rim);
  o_color = vec4(c, v_color.a);
}
)";

void upload_mesh(const UnitMesh& mesh, GLuint& vao, GLuint& vbo, GLuint& ibo, GLuint instance_vbo) {
  glGenVertexArrays(1, &vao);
  glGenBuffers(1, &vbo);
  glGenBuffers(1, &ibo);
  glBindVertexArray(vao);
  glBindBuffer(GL_ARRAY_BUFFER, vbo);
  glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(mesh.positions.size() * sizeof(float)),
               mesh.positions.data(), GL_STATIC_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 3 * sizeof(float), nullptr);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ibo);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(mesh.indices.size() * sizeof(std::uint16_t)),
               mesh.indices.data(), GL_STATIC_DRAW);
  glBindBuffer(GL_ARRAY_BUFFER, instance_vbo);
  for (GLuint a = 1; a <= 3; ++a) {
    glEnableVertexAttribArray(a);
    glVertexAttribDivisor(a, 1);
  }
  glBindVertexArray(0);
}

// Points the instance attributes of the bound VAO at `first` records into the instance buffer
// (GL 3.3 has no base-instance draws).
void point_instances_at(size_t first) {
  const size_t base = first * sizeof(MeshInstance);
  const GLsizei stride = sizeof(MeshInstance);
  glVertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, stride,
                        reinterpret_cast<void*>(base + offsetof(MeshInstance, p0)));
  glVertexAttribPointer(2, 4, GL_FLOAT, GL_FALSE, stride,
                        reinterpret_cast<void*>(base + offsetof(MeshInstance, p1)));
  glVertexAttribPointer(3, 4, GL_FLOAT, GL_FALSE, stride,
                        reinterpret_cast<void*>(base + offsetof(MeshInstance, color)));
}
}  // namespace

Status skeleton_renderer_create(SkeletonRenderer& r) {
  Result<GLuint> program = gl_program_build("skeleton", kVertexShader, kFragmentShader);
  if (!program) return Error{program.error()};
  r.program = *program;
  r.u_view_proj = glGetUniformLocation(r.program, "u_view_proj");
  r.u_cylinder = glGetUniformLocation(r.program, "u_cylinder");
  r.u_eye = glGetUniformLocation(r.program, "u_eye");
  r.u_light_dir = glGetUniformLocation(r.program, "u_light_dir");
  glGenBuffers(1, &r.instance_vbo);
  const UnitMesh sphere = make_unit_sphere(8, 5);
  const UnitMesh cylinder = make_unit_cylinder(12);
  upload_mesh(sphere, r.sphere_vao, r.sphere_vbo, r.sphere_ibo, r.instance_vbo);
  upload_mesh(cylinder, r.cylinder_vao, r.cylinder_vbo, r.cylinder_ibo, r.instance_vbo);
  r.sphere_index_count = GLsizei(sphere.indices.size());
  r.cylinder_index_count = GLsizei(cylinder.indices.size());
  return ok_status();
}

void skeleton_renderer_destroy(SkeletonRenderer& r) {
  const GLuint vaos[] = {r.sphere_vao, r.cylinder_vao};
  const GLuint buffers[] = {r.sphere_vbo, r.sphere_ibo, r.cylinder_vbo, r.cylinder_ibo,
                            r.instance_vbo};
  glDeleteVertexArrays(2, vaos);
  glDeleteBuffers(5, buffers);
  if (r.program) glDeleteProgram(r.program);
  r = SkeletonRenderer{};
}

void skeleton_renderer_draw(SkeletonRenderer& r, const glm::mat4& view_proj, const glm::vec3& eye,
                            const std::vector<MeshInstance>& cylinders,
                            const std::vector<MeshInstance>& spheres) {
  if (cylinders.empty() && spheres.empty()) return;
  const size_t total = cylinders.size() + spheres.size();
  glBindBuffer(GL_ARRAY_BUFFER, r.instance_vbo);
  // Orphan and refill: the driver hands back fresh storage instead of stalling on the last frame.
  glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(total * sizeof(MeshInstance)), nullptr, GL_STREAM_DRAW);
  glBufferSubData(GL_ARRAY_BUFFER, 0, GLsizeiptr(cylinders.size() * sizeof(MeshInstance)),
                  cylinders.data());
  glBufferSubData(GL_ARRAY_BUFFER, GLintptr(cylinders.size() * sizeof(MeshInstance)),
                  GLsizeiptr(spheres.size() * sizeof(MeshInstance)), spheres.data());

  glUseProgram(r.program);
  glUniformMatrix4fv(r.u_view_proj, 1, GL_FALSE, glm::value_ptr(view_proj));
  glUniform3f(r.u_eye, eye.x, eye.y, eye.z);
  const glm::vec3 light = glm::normalize(glm::vec3(0.35f, 0.85f, 0.45f));  // not per pixel
  glUniform3f(r.u_light_dir, light.x, light.y, light.z);
  if (!cylinders.empty()) {
    glBindVertexArray(r.cylinder_vao);
    point_instances_at(0);
    glUniform1i(r.u_cylinder, 1);
    glDrawElementsInstanced(GL_TRIANGLES, r.cylinder_index_count, GL_UNSIGNED_SHORT, nullptr,
                            GLsizei(cylinders.size()));
  }
  if (!spheres.empty()) {
    glBindVertexArray(r.sphere_vao);
    point_instances_at(cylinders.size());
    glUniform1i(r.u_cylinder, 0);
    glDrawElementsInstanced(GL_TRIANGLES, r.sphere_index_count, GL_UNSIGNED_SHORT, nullptr,
                            GLsizei(spheres.size()));
  }
  glBindVertexArray(0);
}

}  // namespace manimo::render
