#include "app/render_verb.hpp"

#include <malloc.h>
#include <sys/mman.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <future>
#include <iostream>
#include <optional>

#include "app/cli/args.hpp"
#include "app/cli/verbs.hpp"
#include "app/options.hpp"
#include "app/scene_builder.hpp"
#include "core/io/document_io.hpp"
#include "render/context.hpp"
#include "render/image.hpp"
#include "render/renderer.hpp"

namespace continuum::app {
namespace {

constexpr const char* kRenderUsage =
    "usage: continuum render [INPUT|-] -o OUT.png [options]\n"
    "\n"
    "Draws INPUT (a document, a fit input or a spline; '-' or no INPUT reads stdin) offscreen and writes an 8-bit RGB "
    "PNG.\n"
    "By default only the curves: dark strokes on an opaque white background.\n"
    "  -o, --output OUT.png   the picture to write (replaced atomically)\n"
    "  --size WxH             pixels (default 1200x800)\n"
    "  --view x0,y0,x1,y1     world rectangle; one scale for x and y, the rectangle enlarged about its centre\n"
    "                         along one axis when aspect ratios differ. Default: the bounds of everything drawn\n"
    "                         plus a 5 % margin, centred. Pixel column c covers x in [x0 + c (x1-x0)/W, ...].\n"
    "  --stroke-width PX      curve width in pixels (default 2)\n"
    "  --grid --knots --polygon --comb   layers: grid and axes, knot glyphs by mode, control polygon and\n"
    "                         handles, curvature combs\n"
    "  --comb-scale S         comb scale in world units^2 (default auto: longest tooth 15 % of the extent)\n"
    "  --select ID,...        draw these knots (ids) selected; --hover ID draws one hovered (screenshot tests)\n"
    "  --editor-style         draw as the editor's canvas does (the document's colours, widths, combs, knots,\n"
    "                         handles, grid, and its stored view unless --view is given)\n"
    "Exit codes: 0 success, 2 usage or input error, 1 no GL context or unwritable output.\n";

/// `render` is a short-lived process whose time went largely to first touches of memory: every fresh 4 KB
/// page costs a fault, ~10 µs on the VMs here, ~9,000 of them in a 1600 x 1000 render of 10^4 segments (the
/// input, the picture's buffers, Mesa's colour buffer, LLVM's relocations). So, before the GL thread starts:
/// - memory freed by any thread is kept and handed out again instead of going back to the kernel to be
///   faulted in afresh: one malloc arena for all threads, no trimming of the heap, and blocks up to 32 MB
///   (the picture's buffers) from the heap rather than from mmap, whose freed blocks are unmapped;
/// - the heap is grown at once by 90 MB that the kernel may back with 2 MB pages (MADV_HUGEPAGE: one
///   fault per 2 MB, a no-op where transparent huge pages are off), then freed for everything after to use;
///   only what is used is ever faulted in. A render of 10^4 segments uses ~22 MB of heap, with its comb
///   ~45 MB, most of it Mesa's for the vertices of the one big draw call.
/// Measured, 1600 x 1000, 10^4 segments: 9,200 faults -> 4,000, 144 -> 114 ms (medians of 21 processes); with
/// the comb, 90 MB instead of 30: draw and PNG 45-61 -> 23-30 ms.
void prepareHeap() {
  mallopt(M_ARENA_MAX, 1);
  mallopt(M_MMAP_THRESHOLD, 32 << 20);  // glibc's maximum on 64-bit systems.
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  // Blocks below the mmap threshold come from the heap, one after the other.
  constexpr std::size_t kBlock = std::size_t{30} << 20;
  constexpr int kBlocks = 3;
  constexpr std::uintptr_t kHugePage = std::uintptr_t{2} << 20;
  void* volatile blocks[kBlocks] = {};  // volatile: the compiler may not drop the malloc/free pairs.
  int n = 0;
  for (; n < kBlocks; ++n) {
    void* block = std::malloc(kBlock);
    if (block == nullptr) break;
    blocks[n] = block;
  }
  // The advice goes to each span of blocks that follow one another (glibc puts a 16-byte header between
  // them); a block from anywhere else (the heap could not grow) is a span of its own.
  auto at = [&](int i) { return reinterpret_cast<std::uintptr_t>(static_cast<void*>(blocks[i])); };
  for (int first = 0; first < n;) {
    int last = first;
    while (last + 1 < n && at(last + 1) > at(last) && at(last + 1) - at(last) <= kBlock + 64) ++last;
    const std::uintptr_t lo = (at(first) + kHugePage - 1) & ~(kHugePage - 1);
    const std::uintptr_t hi = (at(last) + kBlock) & ~(kHugePage - 1);
    if (hi > lo) (void)madvise(reinterpret_cast<void*>(lo), hi - lo, MADV_HUGEPAGE);
    first = last + 1;
  }
  while (n > 0) std::free(blocks[--n]);
}

/// What the GL thread draws once the input is read: the geometry is built by the reading thread, which
/// has time for it while the GL thread loads the library (a 10^4-segment spline with its comb: ~15 ms of
/// CPU here).
struct Frame {
  render::PreparedFrame prepared;
};

/// The GL side of `render`, on a thread of its own: loads libOSMesa (and LLVM), creates the context and
/// compiles the shaders — about 75 ms here that need nothing from the input, spent while the
/// calling thread reads and parses it and builds the frame — then waits for the frame (none: the input was
/// refused), draws it and writes the PNG straight from the context's buffer. Every GL object is made, used
/// and destroyed on this thread. Returns the exit code and the message of a failure.
std::pair<int, std::string> drawOffscreen(render::Size size, std::future<std::optional<Frame>> frame,
                                          const std::string& output) {
  auto context = render::OsMesaContext::create(size);
  if (!context) return {1, "no offscreen GL context: " + context.error().message};
  auto renderer = render::Renderer::create();
  if (!renderer) return {1, "cannot set up the renderer: " + renderer.error().message};
  const std::optional<Frame> job = frame.get();
  if (!job) return {0, {}};
  (*renderer)->draw(job->prepared);
  (*context)->present();
  const render::RgbaPixels pixels{(*context)->pixels(), size.width, size.height, /*bottomFirst=*/true};
  if (auto st = render::writePng(pixels, output); !st) return {1, st.error().message};
  return {0, {}};
}

/// The bounds of everything drawn plus a margin of 5 % of the larger side on every side.
core::Box<2> withMargin(core::Box<2> box) {
  const core::Vec2 size = box.hi - box.lo;
  const double margin = 0.05 * std::max(size.x, size.y);
  box.lo -= core::Vec2(margin);
  box.hi += core::Vec2(margin);
  return box;
}

/// Hands the GL thread "no frame" unless a frame was handed over: declared after the thread's future, it runs
/// first when an exception unwinds this function, so the future's destructor does not wait for a thread
/// that waits for a frame.
class FrameGuard {
 public:
  explicit FrameGuard(std::promise<std::optional<Frame>>& frame) : frame_(frame) {}
  FrameGuard(const FrameGuard&) = delete;
  FrameGuard& operator=(const FrameGuard&) = delete;
  ~FrameGuard() {
    if (!handed_) frame_.set_value(std::nullopt);
  }
  void hand(std::optional<Frame> frame) {
    handed_ = true;
    frame_.set_value(std::move(frame));
  }

 private:
  std::promise<std::optional<Frame>>& frame_;
  bool handed_ = false;
};

int renderVerb(const std::vector<std::string>& args, std::istream& in, std::ostream& out, std::ostream& err) {
  auto parsed = cli::parseArgs(args, {"o", "output", "size", "view", "stroke-width", "comb-scale", "select", "hover"},
                               {"grid", "knots", "polygon", "comb", "editor-style"});
  auto fail = [&](const std::string& message, int code) {
    err << "render: " << message << "\n";
    return code;
  };
  if (!parsed) return fail(parsed.error().message, 2);
  if (parsed->help) {
    out << kRenderUsage;
    return 0;
  }
  if (parsed->positional.size() > 1)
    return fail("expected one INPUT file, got " + std::to_string(parsed->positional.size()), 2);
  auto output = parsed->value("o");
  if (!output) output = parsed->value("output");
  if (!output || output->empty()) return fail("-o OUT.png is required", 2);

  SceneOptions options;
  options.grid = parsed->flag("grid");
  options.knots = parsed->flag("knots");
  options.polygon = parsed->flag("polygon");
  options.comb = parsed->flag("comb");
  options.editorStyle = parsed->flag("editor-style");
  render::Size size{1200, 800};
  if (auto s = parsed->value("size")) {
    auto r = parseSize(*s);
    if (!r) return fail(r.error().message, 2);
    size = *r;
  }
  if (auto w = parsed->value("stroke-width")) {
    auto v = cli::parseNumber(*w);
    if (!v || !(*v > 0) || *v > 1000)
      return fail("--stroke-width wants a width in pixels in (0, 1000], not '" + *w + "'", 2);
    options.strokeWidthPx = static_cast<float>(*v);
  }
  if (auto c = parsed->value("comb-scale")) {
    auto v = cli::parseNumber(*c);
    if (!v || !(*v > 0)) return fail("--comb-scale wants a positive number (world units^2), not '" + *c + "'", 2);
    options.combScale = *v;
  }
  if (auto sel = parsed->value("select")) {
    size_t start = 0;
    while (start <= sel->size()) {
      const size_t comma = sel->find(',', start);
      const std::string item = sel->substr(start, comma == std::string::npos ? std::string::npos : comma - start);
      const auto id = cli::parseNumber(item);
      if (!id || *id < 1 || *id != std::floor(*id) || *id > 1e15)
        return fail("--select wants knot ids (positive integers) separated by commas, not '" + *sel + "'", 2);
      options.selected.insert(static_cast<std::int64_t>(*id));
      if (comma == std::string::npos) break;
      start = comma + 1;
    }
  }
  if (auto h = parsed->value("hover")) {
    const auto id = cli::parseNumber(*h);
    if (!id || *id < 1 || *id != std::floor(*id) || *id > 1e15)
      return fail("--hover wants a knot id (a positive integer), not '" + *h + "'", 2);
    options.hovered = static_cast<std::int64_t>(*id);
  }
  std::optional<core::Box<2>> view;
  if (auto v = parsed->value("view")) {
    auto r = parseView(*v);
    if (!r) return fail(r.error().message, 2);
    view = core::Box<2>{};
    view->add(core::Vec2(r->x0, r->y0));
    view->add(core::Vec2(r->x1, r->y1));
  }

  // From here on a second thread sets up GL while this one reads the input.
  prepareHeap();
  std::promise<std::optional<Frame>> frame;
  auto gl = std::async(std::launch::async, drawOffscreen, size, frame.get_future(), *output);
  FrameGuard guard(frame);
  auto refuse = [&](const std::string& message) {
    guard.hand(std::nullopt);
    gl.wait();
    return fail(message, 2);
  };

  auto text = cli::readInput(parsed->positional.empty() ? "" : parsed->positional[0], in);
  if (!text) return refuse(text.error().message);
  auto opened = core::openInput(*text);
  if (!opened) return refuse(opened.error().message);
  const core::Document& doc = opened->document;
  render::Scene scene = buildScene(doc, options);

  core::Box<2> world;
  if (view) {
    world = *view;
  } else if (options.editorStyle && opened->kind == core::InputKind::Document) {
    world.add(core::Vec2(doc.view.x0, doc.view.y0));
    world.add(core::Vec2(doc.view.x1, doc.view.y1));
  } else {
    world = withMargin(sceneBounds(scene));
    if (world.empty()) {
      world.add(core::Vec2(doc.view.x0, doc.view.y0));
      world.add(core::Vec2(doc.view.x1, doc.view.y1));
    }
  }
  const render::ScreenRect canvas{0.0, 0.0, static_cast<double>(size.width), static_cast<double>(size.height)};
  const render::View v = render::View::fitting(world, canvas);
  if (view) {
    // The View clamps its scale so zooming can never lose all precision; a --view beyond that range would
    // silently show another rectangle than asked for.
    const double scale = std::min(size.width / (view->hi.x - view->lo.x), size.height / (view->hi.y - view->lo.y));
    if (scale < render::View::kMinScale || scale > render::View::kMaxScale) {
      char message[200];
      std::snprintf(message, sizeof message, "--view maps %g pixels to a world unit; the renderer supports %g to %g",
                    scale, render::View::kMinScale, render::View::kMaxScale);
      return refuse(message);
    }
  }

  Frame prepared;
  render::Renderer::prepare(scene, v, size, 1.0, prepared.prepared);
  guard.hand(std::move(prepared));
  const auto [code, message] = gl.get();
  if (code != 0) return fail(message, code);
  return 0;
}

}  // namespace

int runRenderVerb(const std::vector<std::string>& args, std::istream& in, std::ostream& out, std::ostream& err) {
  try {
    return renderVerb(args, in, out, err);
  } catch (const std::exception& e) {  // Out of memory and the like, on either thread; as the other verbs.
    err << "render: internal error: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace continuum::app
