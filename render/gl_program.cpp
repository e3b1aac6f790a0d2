#include "render/gl_program.h"

#include <string>

namespace manimo::render {

namespace {
std::string one_line(std::string log) {
  for (char& c : log)
    if (c == '\n' || c == '\r') c = ' ';
  while (!log.empty() && log.back() == ' ') log.pop_back();
  return log;
}

Result<GLuint> compile(const char* name, GLenum type, const char* src) {
  const GLuint shader = glCreateShader(type);
  glShaderSource(shader, 1, &src, nullptr);
  glCompileShader(shader);
  GLint ok = 0;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok) return shader;
  GLint len = 0;
  glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &len);
  std::string log(static_cast<size_t>(len > 0 ? len : 1), '\0');
  glGetShaderInfoLog(shader, len, nullptr, log.data());
  glDeleteShader(shader);
  return Error{std::string(name) + (type == GL_VERTEX_SHADER ? " vertex" : " fragment") +
               " shader does not compile: " + one_line(log.c_str())};
}
}  // namespace

Result<GLuint> gl_program_build(const char* name, const char* vertex_src,
                                const char* fragment_src) {
  Result<GLuint> vs = compile(name, GL_VERTEX_SHADER, vertex_src);
  if (!vs) return Error{vs.error()};
  Result<GLuint> fs = compile(name, GL_FRAGMENT_SHADER, fragment_src);
  if (!fs) {
    glDeleteShader(*vs);
    return Error{fs.error()};
  }
  const GLuint program = glCreateProgram();
  glAttachShader(program, *vs);
  glAttachShader(program, *fs);
  glLinkProgram(program);
  glDeleteShader(*vs);  // flagged; freed with the program
  glDeleteShader(*fs);
  GLint ok = 0;
  glGetProgramiv(program, GL_LINK_STATUS, &ok);
  if (ok) return program;
  GLint len = 0;
  glGetProgramiv(program, GL_INFO_LOG_LENGTH, &len);
  std::string log(static_cast<size_t>(len > 0 ? len : 1), '\0');
  glGetProgramInfoLog(program, len, nullptr, log.data());
  glDeleteProgram(program);
  return Error{std::string(name) + " shader does not link: " + one_line(log.c_str())};
}

}  // namespace manimo::render
