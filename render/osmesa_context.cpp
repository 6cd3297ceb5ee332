// OsMesaContext. This file includes OSMesa's header, which pulls in the system <GL/gl.h>: it must call
// no gl* function itself (libOSMesa and libGL both export them); GL calls go through gl_loader.
// libOSMesa is opened with dlopen on first use rather than linked: it pulls in LLVM, whose loading costs
// ~0.1 s of every process start, and the headless verbs other than `render` never need it.
#include <GL/osmesa.h>
#include <dlfcn.h>

#include <cstring>
#include <string>
#include <thread>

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

const OsMesaApi& osmesa() {
  static const OsMesaApi api = [] {
    OsMesaApi a;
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

}  // namespace

core::Result<std::unique_ptr<OsMesaContext>> OsMesaContext::create(Size size, const OsMesaOptions& options) {
  if (size.width <= 0 || size.height <= 0 || size.width > 16384 || size.height > 16384) {
    return core::Error{"offscreen size " + std::to_string(size.width) + "x" + std::to_string(size.height) +
                       " is out of range (1 to 16384 pixels each way)"};
  }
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
  // The buffer is cleared on a second thread while this one loads the library and creates the context:
  // the first touch of fresh memory costs a page fault per 4 KB (~17 ms for 1600 x 1000 on the VMs here),
  // loading libOSMesa and LLVM ~70 ms. With prefaultColourBuffer that thread also touches a block as large
  // as the colour buffer Mesa allocates when the context is first made current; it is freed just before,
  // so that Mesa's allocation can take its pages.
  const std::size_t bytes = static_cast<std::size_t>(size.width) * size.height * 4;
  std::unique_ptr<std::uint8_t[]> buffer(new std::uint8_t[bytes]);
  // glibc serves blocks above its mmap threshold (at most 32 MB) from mmap and unmaps them when freed, so a
  // larger spare could never be reused: no prefault for pictures beyond ~2900 x 2900.
  constexpr std::size_t kLargestReusable = std::size_t{32} << 20;
  const std::size_t spareBytes = bytes + 65536;  // Mesa's colour buffer is a little larger than w h 4.
  const bool prefault = options.prefaultColourBuffer && spareBytes <= kLargestReusable;
  std::unique_ptr<std::uint8_t[]> spare(prefault ? new std::uint8_t[spareBytes] : nullptr);
  std::jthread clearing([data = buffer.get(), bytes, s = spare.get(), spareBytes] {
    std::memset(data, 0, bytes);
    if (s != nullptr) std::memset(s, 0, spareBytes);
  });
  const std::string& error = osmesa().error;
  OSMesaContext context = error.empty() ? osmesa().createContextAttribs(attributes, nullptr) : nullptr;
  clearing.join();
  spare.reset();
  if (!error.empty()) return core::Error{error};
  if (context == nullptr) return core::Error{"OSMesa could not create an OpenGL 3.3 core context"};
  std::unique_ptr<OsMesaContext> result(new OsMesaContext(context, size, std::move(buffer)));
  if (auto current = result->makeCurrent(); !current) return current.error();
  return result;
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
