// OsMesaContext. This file includes OSMesa's header, which pulls in the system <GL/gl.h>: it must call
// no gl* function itself (libOSMesa and libGL both export them); GL calls go through gl_loader.
// libOSMesa is opened with dlopen on first use rather than linked: it pulls in LLVM, whose loading costs
// ~0.1 s of every process start, and the headless verbs other than `render` never need it.
#include <GL/osmesa.h>
#include <dlfcn.h>
#include <link.h>
#include <sys/mman.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstring>
#include <new>
#include <string>
#include <thread>
#include <utility>
#include <vector>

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

/// The writable, file-backed part of a loaded object: where the dynamic loader writes its relocations.
struct WritableSegment {
  std::string object;
  std::uintptr_t begin = 0, end = 0;
};

/// The writable segments of the objects loaded now. Empty if memory runs out: the callback runs while the
/// loader holds its lock, and must not throw through it.
std::vector<WritableSegment> writableSegments() {
  std::vector<WritableSegment> found;
  const int failed = dl_iterate_phdr(
      [](dl_phdr_info* info, std::size_t, void* out) {
        const std::uintptr_t page = 4096;
        try {
          for (int i = 0; i < info->dlpi_phnum; ++i) {
            const ElfW(Phdr)& ph = info->dlpi_phdr[i];
            if (ph.p_type != PT_LOAD || (ph.p_flags & PF_W) == 0 || ph.p_filesz == 0) continue;
            const std::uintptr_t begin = (info->dlpi_addr + ph.p_vaddr) & ~(page - 1);
            const std::uintptr_t end = (info->dlpi_addr + ph.p_vaddr + ph.p_filesz + page - 1) & ~(page - 1);
            static_cast<std::vector<WritableSegment>*>(out)->push_back(
                {info->dlpi_name != nullptr ? info->dlpi_name : "", begin, end});
          }
        } catch (...) {
          return 1;
        }
        return 0;
      },
      &found);
  if (failed != 0) found.clear();
  return found;
}

#ifdef MADV_POPULATE_WRITE
/// Whether the kernel knows MADV_POPULATE_WRITE (Linux 5.14), tried on a page of our own: on a segment the
/// loader has already made read-only again, it fails with the same EINVAL an older kernel gives.
bool populateWriteWorks() {
  void* page = mmap(nullptr, 4096, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (page == MAP_FAILED) return false;
  const bool works = madvise(page, 4096, MADV_POPULATE_WRITE) == 0;
  munmap(page, 4096);
  return works;
}
#endif

/// Runs `load` (a dlopen) while a second thread faults in the writable segments of the objects it maps,
/// as soon as each appears and before the loader relocates it. The loader maps libOSMesa and its
/// libraries within a few milliseconds and then spends ~50 ms relocating them, mostly LLVM: ~380,000
/// relocations written over 8.5 MB, each fresh page a copy-on-write fault (~10 µs on the VMs here; ~2,100
/// of them). MADV_POPULATE_WRITE takes those faults in one call, on the other core, and changes no byte: a
/// page the loader has written already is left as it is, and a segment it has already made read-only again
/// is refused and skipped. LLVM goes first, being relocated before libOSMesa and being most of the work.
/// Nothing of this happens where the kernel lacks the advice (before Linux 5.14).
template <class Load>
void* loadWithPrefault(Load load) {
#ifdef MADV_POPULATE_WRITE
  if (!populateWriteWorks()) return load();
  std::atomic<bool> loaded{false};
  // Segments seen, by object and address (an object unloaded by a failed attempt may come back elsewhere);
  // those of objects loaded before were relocated long ago.
  std::vector<std::pair<std::string, std::uintptr_t>> seen;
  for (const WritableSegment& s : writableSegments()) seen.emplace_back(s.object, s.begin);
  // Stops when the loading ends, or when the jthread is asked to (load() threw and it is being destroyed).
  std::jthread prefault([&loaded, seen = std::move(seen)](std::stop_token stop) mutable {
    auto done = [&] { return loaded.load(std::memory_order_relaxed) || stop.stop_requested(); };
    try {
      while (!done()) {
        std::vector<WritableSegment> fresh;
        for (WritableSegment& s : writableSegments())
          if (std::find(seen.begin(), seen.end(), std::pair(s.object, s.begin)) == seen.end())
            fresh.push_back(std::move(s));
        auto next = std::find_if(fresh.begin(), fresh.end(), [](const WritableSegment& s) {
          return s.object.find("libLLVM") != std::string::npos;
        });
        if (next == fresh.end()) next = fresh.begin();
        if (next == fresh.end()) {
          std::this_thread::sleep_for(std::chrono::microseconds(100));
          continue;
        }
        seen.emplace_back(next->object, next->begin);
        constexpr std::uintptr_t kChunk = std::uintptr_t{1} << 20;  // Checks for the end of loading in between.
        for (std::uintptr_t at = next->begin; at < next->end && !done(); at += kChunk) {
          if (madvise(reinterpret_cast<void*>(at), std::min(kChunk, next->end - at), MADV_POPULATE_WRITE) != 0)
            break;  // Read-only again (relocated), or unmapped (the load failed): on to the next object.
        }
      }
    } catch (...) {  // Out of memory: the prefault is only an optimization.
    }
  });
  void* library = load();
  loaded = true;
  return library;
#else
  return load();
#endif
}

const OsMesaApi& osmesa() {
  static const OsMesaApi api = [] {
    OsMesaApi a;
    void* library = loadWithPrefault([] {
      void* handle = nullptr;
      for (const char* name : {"libOSMesa.so.8", "libOSMesa.so"}) {
        handle = dlopen(name, RTLD_NOW | RTLD_LOCAL);
        if (handle != nullptr) break;
      }
      return handle;
    });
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
  // The buffer is allocated and cleared on a second thread while this one loads the library and creates
  // the context: the first touch of fresh memory costs a page fault per 4 KB (~17 ms for 1600 x 1000 on the
  // VMs here), loading libOSMesa and LLVM ~50 ms. With prefaultColourBuffer that thread also touches a block
  // as large as the colour buffer Mesa allocates when the context is first made current; it is freed just
  // before, so that Mesa's allocation can take its pages.
  const std::size_t bytes = static_cast<std::size_t>(size.width) * size.height * 4;
  // glibc serves blocks above its mmap threshold (at most 32 MB) from mmap and unmaps them when freed, so a
  // larger spare could never be reused: no prefault for pictures beyond ~2900 x 2900.
  constexpr std::size_t kLargestReusable = std::size_t{32} << 20;
  const std::size_t spareBytes = bytes + 65536;  // Mesa's colour buffer is a little larger than w h 4.
  const bool prefault = options.prefaultColourBuffer && spareBytes <= kLargestReusable;
  std::unique_ptr<std::uint8_t[]> buffer, spare;
  std::jthread clearing([&buffer, bytes, &spare, spareBytes, prefault] {
    buffer.reset(new (std::nothrow) std::uint8_t[bytes]);  // Out of memory is thrown below, on this thread.
    if (buffer == nullptr) return;
    std::memset(buffer.get(), 0, bytes);
    if (!prefault) return;
    spare.reset(new (std::nothrow) std::uint8_t[spareBytes]);
    if (spare != nullptr) std::memset(spare.get(), 0, spareBytes);
  });
  const std::string& error = osmesa().error;
  OSMesaContext context = error.empty() ? osmesa().createContextAttribs(attributes, nullptr) : nullptr;
  clearing.join();
  spare.reset();
  if (!error.empty()) return core::Error{error};
  if (buffer == nullptr) {
    if (context != nullptr) osmesa().destroyContext(context);
    throw std::bad_alloc();
  }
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

core::Status OsMesaContext::resize(Size size) {
  if (size.width <= 0 || size.height <= 0 || size.width > 16384 || size.height > 16384)
    return core::Error{"offscreen size " + std::to_string(size.width) + "x" + std::to_string(size.height) +
                       " is out of range (1 to 16384 pixels each way)"};
  std::unique_ptr<std::uint8_t[]> buffer(new std::uint8_t[static_cast<std::size_t>(size.width) * size.height * 4]());
  std::swap(buffer, buffer_);
  const Size old = size_;
  size_ = size;
  if (auto st = makeCurrent(); !st) {
    std::swap(buffer, buffer_);
    size_ = old;
    (void)makeCurrent();
    return st;
  }
  return core::Ok{};
}

GlProc OsMesaContext::getProcAddress(const char* name) const {
  return osmesaProc(name);
}

void OsMesaContext::present() {
  finishGl();
}

}  // namespace continuum::render
