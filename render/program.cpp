#include "render/program.hpp"

#include <algorithm>
#include <string>

#include <glad/gl.h>

namespace continuum::render {

namespace {

core::Result<GLuint> compile(GLenum type, const char* source, const char* name) {
  const GLuint shader = glCreateShader(type);
  glShaderSource(shader, 1, &source, nullptr);
  glCompileShader(shader);
  GLint ok = GL_FALSE;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok != GL_TRUE) {
    GLint length = 0;
    glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
    std::string log(static_cast<std::size_t>(std::max(length, 1)), '\0');
    glGetShaderInfoLog(shader, length, nullptr, log.data());
    glDeleteShader(shader);
    return core::Error{std::string("shader ") + name + " does not compile: " + log.c_str()};
  }
  return shader;
}

}  // namespace

core::Result<unsigned int> linkProgram(const ProgramSource& source) {
  auto vs = compile(GL_VERTEX_SHADER, source.vertex, source.name);
  if (!vs) return vs.error();
  auto fs = compile(GL_FRAGMENT_SHADER, source.fragment, source.name);
  if (!fs) {
    glDeleteShader(*vs);
    return fs.error();
  }
  const GLuint program = glCreateProgram();
  glAttachShader(program, *vs);
  glAttachShader(program, *fs);
  glLinkProgram(program);
  glDetachShader(program, *vs);
  glDetachShader(program, *fs);
  glDeleteShader(*vs);
  glDeleteShader(*fs);
  GLint ok = GL_FALSE;
  glGetProgramiv(program, GL_LINK_STATUS, &ok);
  if (ok != GL_TRUE) {
    GLint length = 0;
    glGetProgramiv(program, GL_INFO_LOG_LENGTH, &length);
    std::string log(static_cast<std::size_t>(std::max(length, 1)), '\0');
    glGetProgramInfoLog(program, length, nullptr, log.data());
    glDeleteProgram(program);
    return core::Error{std::string("shader program ") + source.name + " does not link: " + log.c_str()};
  }
  return program;
}

}  // namespace continuum::render
