// OsMesaContext. This file includes OSMesa's header, which pulls in the system <GL/gl.h>: it must call
// no gl* function itself (libOSMesa and libGL both export them); GL calls go through gl_loader.
// libOSMesa is opened with dlopen on first use rather than linked: it pulls in LLVM, which the verbs that
// never render should not pay for at start-up.
#include <GL/osmesa.h>
#include <dlfcn.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <system_error>

#include <string>
#include <utility>

#include "render/context.hpp"
#include "render/gl_loader.hpp"

namespace continuum::render {

namespace {

/// The OSMesa entry points this file uses, resolved from the library at run time.
struct OsMesaApi {
  decltype(&OSMesaCreateContextAttribs) createContextAttribs = nullptr;
  decltype(&OSMesaMakeCurrent) makeCurrent = nullptr;
  decltype(&OSMesaDestroyContext) destroyContext = nullptr;
  decltype(&OSMesaGetProcAddress) getProcAddress = nullptr;
  std::string error;
};

template <class F>
void resolve(void* library, const char* name, F& out, std::string& error) {
  out = reinterpret_cast<F>(dlsym(library, name));
  if (out == nullptr && error.empty()) error = std::string("libOSMesa lacks ") + name;
}

/// Mesa keeps a shader cache in $MESA_SHADER_CACHE_DIR, else $XDG_CACHE_HOME/mesa_shader_cache, else
/// $HOME/.cache/mesa_shader_cache, and says on stderr when it cannot make that folder: a warning on every
/// successful run of a program whose stderr is for its own messages. The folder is made here, as Mesa would
/// make it; where that fails, the cache is turned off instead (unless the user chose either way).
void quietShaderCache() {
  if (std::getenv("MESA_SHADER_CACHE_DISABLE") != nullptr) return;
  std::string dir;
  if (const char* own = std::getenv("MESA_SHADER_CACHE_DIR"); own != nullptr && *own != '\0') {
    dir = own;
  } else if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg != nullptr && *xdg != '\0') {
    dir = std::string(xdg) + "/mesa_shader_cache";
  } else if (const char* home = std::getenv("HOME"); home != nullptr && *home != '\0') {
    dir = std::string(home) + "/.cache/mesa_shader_cache";
  } else {
    return;  // Mesa then finds no folder and stays quiet.
  }
  std::error_code failed;
  std::filesystem::create_directories(dir, failed);
  if (failed || ::access(dir.c_str(), W_OK | X_OK) != 0) ::setenv("MESA_SHADER_CACHE_DISABLE", "true", 0);
}

const OsMesaApi& osmesa() {
  static const OsMesaApi api = [] {
    OsMesaApi a;
    quietShaderCache();
    void* library = nullptr;
    for (const char* name : {"libOSMesa.so.8", "libOSMesa.so"}) {
      library = dlopen(name, RTLD_NOW | RTLD_LOCAL);
      if (library != nullptr) break;
    }
    if (library == nullptr) {
      const char* why = dlerror();
      a.error = std::string("cannot load libOSMesa (Debian: libosmesa6): ") + (why ? why : "not found");
      return a;
    }
    resolve(library, "OSMesaCreateContextAttribs", a.createContextAttribs, a.error);
    resolve(library, "OSMesaMakeCurrent", a.makeCurrent, a.error);
    resolve(library, "OSMesaDestroyContext", a.destroyContext, a.error);
    resolve(library, "OSMesaGetProcAddress", a.getProcAddress, a.error);
    return a;  // The library stays loaded for the life of the process.
  }();
  return api;
}

GlProc osmesaProc(const char* name) {
  return reinterpret_cast<GlProc>(osmesa().getProcAddress(name));
}

/// Refuses a size out of range (1 to 16384 pixels each way).
core::Status checkSize(Size size) {
  if (size.width <= 0 || size.height <= 0 || size.width > 16384 || size.height > 16384) {
    return core::Error{"offscreen size " + std::to_string(size.width) + "x" + std::to_string(size.height) +
                       " is out of range (1 to 16384 pixels each way)"};
  }
  return core::Ok{};
}

/// A zeroed RGBA buffer of `size` pixels.
std::unique_ptr<std::uint8_t[]> zeroedBuffer(Size size) {
  return std::make_unique<std::uint8_t[]>(static_cast<std::size_t>(size.width) * size.height * 4);
}

}  // namespace

core::Result<std::unique_ptr<OsMesaContext>> OsMesaContext::create(Size size) {
  if (auto valid = checkSize(size); !valid) return valid.error();
  if (!osmesa().error.empty()) return core::Error{osmesa().error};
  const int attributes[] = {OSMESA_FORMAT,
                            OSMESA_RGBA,
                            OSMESA_DEPTH_BITS,  // The renderer and ImGui use neither depth nor stencil; without
                            0,                  // them Mesa allocates and clears two buffers fewer per frame.
                            OSMESA_STENCIL_BITS,
                            0,
                            OSMESA_PROFILE,
                            OSMESA_CORE_PROFILE,
                            OSMESA_CONTEXT_MAJOR_VERSION,
                            3,
                            OSMESA_CONTEXT_MINOR_VERSION,
                            3,
                            0};
  OSMesaContext context = osmesa().createContextAttribs(attributes, nullptr);
  if (context == nullptr) return core::Error{"OSMesa could not create an OpenGL 3.3 core context"};
  std::unique_ptr<OsMesaContext> result(new OsMesaContext(context, size, zeroedBuffer(size)));
  if (auto current = result->makeCurrent(); !current) return current.error();
  return result;
}

core::Status OsMesaContext::resize(Size size) {
  if (auto valid = checkSize(size); !valid) return valid.error();
  std::unique_ptr<std::uint8_t[]> previous = std::exchange(buffer_, zeroedBuffer(size));
  const Size previousSize = std::exchange(size_, size);
  if (auto current = makeCurrent(); !current) {
    buffer_ = std::move(previous);
    size_ = previousSize;
    (void)makeCurrent();
    return current.error();
  }
  return core::Ok{};
}

OsMesaContext::OsMesaContext(osmesa_context* context, Size size, std::unique_ptr<std::uint8_t[]> buffer)
    : context_(context), size_(size), buffer_(std::move(buffer)) {}

OsMesaContext::~OsMesaContext() {
  if (context_ != nullptr) osmesa().destroyContext(context_);
}

core::Status OsMesaContext::makeCurrent() {
  if (!osmesa().makeCurrent(context_, buffer_.get(), GL_UNSIGNED_BYTE, size_.width, size_.height)) {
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
