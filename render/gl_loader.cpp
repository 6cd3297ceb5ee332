#include "render/gl_loader.hpp"

#include <string>
#include <type_traits>

#include <glad/gl.h>

namespace continuum::render {

static_assert(std::is_same_v<GlProcLoader, GLADloadfunc>, "glad's loader type is a plain getProcAddress");

core::Status loadGl(GlProcLoader loader) {
  const int version = gladLoadGL(loader);
  if (version == 0) return core::Error{"could not load the OpenGL functions of the current context"};
  const int major = GLAD_VERSION_MAJOR(version);
  const int minor = GLAD_VERSION_MINOR(version);
  if (major < 3 || (major == 3 && minor < 3)) {
    return core::Error{"the context offers OpenGL " + std::to_string(major) + "." + std::to_string(minor) +
                       ", Continuum needs 3.3 core"};
  }
  return core::Ok{};
}

void finishGl() {
  glFinish();
}

std::string glVersionString() {
  if (glad_glGetString == nullptr) return {};
  const auto* s = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  return s != nullptr ? std::string(s) : std::string();
}

}  // namespace continuum::render
