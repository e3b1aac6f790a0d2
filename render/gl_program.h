// A linked GLSL 330 core program built from vertex and fragment source. Compile and link
// failures come back as one-line errors carrying the driver's log.
#pragma once
#include <glad/gl.h>

#include "core/base/result.h"

namespace manimo::render {

// `name` labels error messages ("skeleton shader: ...").
Result<GLuint> gl_program_build(const char* name, const char* vertex_src, const char* fragment_src);

}  // namespace manimo::render
