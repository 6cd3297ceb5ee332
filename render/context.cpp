#include "render/context.hpp"

namespace continuum::render {

core::Result<std::unique_ptr<GlContext>> createOffscreenContext(Size size) {
  auto osmesa = OsMesaContext::create(size);
  if (!osmesa) {
    return core::Error{"no offscreen OpenGL 3.3 core context: " + osmesa.error().message +
                       " (is Mesa's libOSMesa installed? Debian: libosmesa6)"};
  }
  return std::unique_ptr<GlContext>(std::move(osmesa).value());
}

}  // namespace continuum::render
