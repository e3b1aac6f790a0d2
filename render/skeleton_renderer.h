// Draws skeletons as lit, instanced tapered cylinders and spheres: two
// indexed meshes, one shared instance buffer, two draw calls per batch. GL objects are
// created once; per frame only the instance data is streamed.
#pragma once
#include <glad/gl.h>

#include <glm/glm.hpp>
#include <vector>

#include "core/base/result.h"
#include "render/instances.h"

namespace manimo::render {

// Valid between skeleton_renderer_create (succeeded) and skeleton_renderer_destroy.
struct SkeletonRenderer {
  GLuint program = 0;
  GLint u_view_proj = -1, u_cylinder = -1, u_eye = -1, u_light_dir = -1;
  GLuint sphere_vao = 0, sphere_vbo = 0, sphere_ibo = 0;
  GLuint cylinder_vao = 0, cylinder_vbo = 0, cylinder_ibo = 0;
  GLsizei sphere_index_count = 0, cylinder_index_count = 0;
  GLuint instance_vbo = 0;
};

Status skeleton_renderer_create(SkeletonRenderer& r);
void skeleton_renderer_destroy(SkeletonRenderer& r);

// Draws one batch with the current depth/blend state (the caller sets translucency).
void skeleton_renderer_draw(SkeletonRenderer& r, const glm::mat4& view_proj, const glm::vec3& eye,
                            const std::vector<MeshInstance>& cylinders,
                            const std::vector<MeshInstance>& spheres);

}  // namespace manimo::render
