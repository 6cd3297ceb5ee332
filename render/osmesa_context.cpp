// OsMesaContext. This file includes OSMesa's header, which pulls in the system <GL/gl.h>: it must call
// no gl* function itself (libOSMesa and libGL both export them); GL calls go through gl_loader.
#include <GL/osmesa.h>

#include <string>

#include "render/context.hpp"
#include "render/gl_loader.hpp"

namespace continuum::render {

namespace {

GlProc osmesaProc(const char* name) {
  return reinterpret_cast<GlProc>(OSMesaGetProcAddress(name));
}

}  // namespace

core::Result<std::unique_ptr<OsMesaContext>> OsMesaContext::create(Size size) {
  if (size.width <= 0 || size.height <= 0 || size.width > 16384 || size.height > 16384) {
    return core::Error{"offscreen size " + std::to_string(size.width) + "x" + std::to_string(size.height) +
                       " is out of range (1 to 16384 pixels each way)"};
  }
  const int attributes[] = {OSMESA_FORMAT,
                            OSMESA_RGBA,
                            OSMESA_DEPTH_BITS,
                            24,
                            OSMESA_STENCIL_BITS,
                            8,
                            OSMESA_PROFILE,
                            OSMESA_CORE_PROFILE,
                            OSMESA_CONTEXT_MAJOR_VERSION,
                            3,
                            OSMESA_CONTEXT_MINOR_VERSION,
                            3,
                            0};
  OSMesaContext context = OSMesaCreateContextAttribs(attributes, nullptr);
  if (context == nullptr) return core::Error{"OSMesa could not create an OpenGL 3.3 core context"};
  std::unique_ptr<OsMesaContext> result(new OsMesaContext(context, size));
  if (auto current = result->makeCurrent(); !current) return current.error();
  return result;
}

OsMesaContext::OsMesaContext(osmesa_context* context, Size size)
    : context_(context), size_(size), buffer_(static_cast<std::size_t>(size.width) * size.height * 4, 0) {}

OsMesaContext::~OsMesaContext() {
  if (context_ != nullptr) OSMesaDestroyContext(context_);
}

core::Status OsMesaContext::makeCurrent() {
  if (!OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, size_.width, size_.height)) {
    return core::Error{"OSMesa could not make its context current on a " + std::to_string(size_.width) + "x" +
                       std::to_string(size_.height) + " buffer"};
  }
  if (auto loaded = loadGl(osmesaProc); !loaded) return core::Error{"OSMesa: " + loaded.error().message};
  return core::Ok{};
}

GlProc OsMesaContext::getProcAddress(const char* name) const {
  return osmesaProc(name);
}

void OsMesaContext::present() {
  finishGl();
}

}  // namespace continuum::render
