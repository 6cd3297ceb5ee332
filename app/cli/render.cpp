// `continuum render` (FORMAT.md): draws documents, fit inputs and splines offscreen (OSMesa) with the scene
// renderer and writes 8-bit RGB PNGs. One process renders any number of pictures through one GL context:
//   continuum render IN -o OUT.png [options]
//   continuum render IN1 -o OUT1.png IN2 -o OUT2.png ... [options]
//   continuum render --jobs LIST [options]        LIST: INPUT<TAB>OUT.png[<TAB>options] per line
// Each picture is exactly what a separate `render` of that job gives. While this thread draws a picture (and
// first, while it sets up GL), the next job's input is read and its geometry built by std::async, and the
// previous picture is compressed and written by another; whatever they throw reaches this thread through
// their futures. With --editor-style, the numbers box and the hodograph inset a document's overlays ask for
// are drawn over the picture by one ImGui frame (app/overlay_panels.hpp), with an ImGui session made for the
// first picture that has them and kept for the rest. Never touches GLFW or the display.
#include "app/cli/render.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <future>
#include <iostream>
#include <new>
#include <optional>
#include <sstream>

#include "app/cli/verbs.hpp"
#include "app/options.hpp"
#include "app/overlay_panels.hpp"
#include "app/scene_builder.hpp"
#include "core/excerpt.hpp"
#include "core/io/document_io.hpp"
#include "render/context.hpp"
#include "render/image.hpp"
#include "render/memory.hpp"
#include "render/renderer.hpp"

namespace continuum::app {
namespace {

constexpr const char* kRenderUsage =
    "usage: continuum render [INPUT|-] -o OUT.png [options]\n"
    "       continuum render IN1 -o OUT1.png IN2 -o OUT2.png ... [options]\n"
    "       continuum render --jobs LIST [options]\n"
    "\n"
    "Draws INPUT (a document, a fit input or a spline; '-' or no INPUT reads stdin) offscreen and writes an 8-bit RGB "
    "PNG.\n"
    "By default only the curves: dark strokes on an opaque white background.\n"
    "  -o, --output OUT.png   the picture to write (replaced atomically; '-' writes it to stdout); the k-th -o\n"
    "                         belongs to the k-th INPUT\n"
    "  --jobs LIST            one job per line of LIST ('-' = stdin): INPUT<TAB>OUT.png, optionally followed by\n"
    "                         <TAB> and that job's own options, which override the ones given here\n"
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
    "                         handles, grid, overlays with their numbers box and hodograph inset, and its\n"
    "                         stored view unless --view is given)\n"
    "  --ui-scale S           with --editor-style: glyphs, stroke widths and the overlays' text and boxes S\n"
    "                         times larger, as the editor draws them at UI scale S (0.5 to 4; default 1)\n"
    "  --no-grid              with --editor-style: no grid (the editor's '#' turned it off)\n"
    "All pictures share one GL context. A job that fails writes nothing and is reported as\n"
    "'render: job K (INPUT): message'; the others still run.\n"
    "Exit codes: 0 success, 2 usage or input error (in any job), 1 no GL context, unwritable output, or a\n"
    "picture or geometry too large for the memory there is.\n";

/// The options a picture is drawn with (every one but -o and --jobs).
const std::set<std::string> kPictureOptions = {"size",   "view",  "stroke-width", "comb-scale",
                                               "select", "hover", "ui-scale"};
const std::set<std::string> kLayerFlags = {"grid", "knots", "polygon", "comb", "editor-style", "no-grid"};

/// How one picture is drawn, from its options.
struct PictureSettings {
  SceneOptions scene;
  render::Size size{1200, 800};
  std::optional<core::Box<2>> view;
};

/// A knot id as --select and --hover take it: a positive integer up to core::kMaxId.
std::optional<std::int64_t> parseKnotId(const std::string& text) {
  const auto id = cli::parseNumber(text);
  if (!id || *id < 1 || *id != std::floor(*id) || *id > static_cast<double>(core::kMaxId)) return std::nullopt;
  return static_cast<std::int64_t>(*id);
}

core::Result<PictureSettings> pictureSettings(const cli::ParsedArgs& args) {
  PictureSettings s;
  s.scene.grid = args.flag("grid");
  s.scene.knots = args.flag("knots");
  s.scene.polygon = args.flag("polygon");
  s.scene.comb = args.flag("comb");
  s.scene.editorStyle = args.flag("editor-style");
  s.scene.editorGrid = !args.flag("no-grid");
  if (auto u = args.value("ui-scale")) {
    auto v = cli::parseNumber(*u);
    if (!v || !(*v >= 0.5 && *v <= 4.0))
      return core::Error{"--ui-scale wants a scale from 0.5 to 4, not '" + core::excerpt(*u) + "'"};
    s.scene.uiScale = static_cast<float>(*v);
  }
  if (auto text = args.value("size")) {
    auto size = parseSize(*text);
    if (!size) return size.error();
    s.size = *size;
  }
  if (auto w = args.value("stroke-width")) {
    auto v = cli::parseNumber(*w);
    if (!v || !(*v > 0) || *v > 1000)
      return core::Error{"--stroke-width wants a width in pixels in (0, 1000], not '" + core::excerpt(*w) + "'"};
    s.scene.strokeWidthPx = static_cast<float>(*v);
  }
  if (auto c = args.value("comb-scale")) {
    auto v = cli::parseNumber(*c);
    if (!v || !(*v > 0))
      return core::Error{"--comb-scale wants a positive number (world units^2), not '" + core::excerpt(*c) + "'"};
    s.scene.combScale = *v;
  }
  if (auto sel = args.value("select")) {
    std::istringstream items(*sel);
    for (std::string item; std::getline(items, item, ',');) {
      const auto id = parseKnotId(item);
      if (!id)
        return core::Error{"--select wants knot ids (positive integers) separated by commas, not '" +
                           core::excerpt(*sel) + "'"};
      s.scene.selected.insert(*id);
    }
    if (s.scene.selected.empty() || sel->back() == ',')
      return core::Error{"--select wants knot ids (positive integers) separated by commas, not '" +
                         core::excerpt(*sel) + "'"};
  }
  if (auto h = args.value("hover")) {
    const auto id = parseKnotId(*h);
    if (!id) return core::Error{"--hover wants a knot id (a positive integer), not '" + core::excerpt(*h) + "'"};
    s.scene.hovered = *id;
  }
  if (auto text = args.value("view")) {
    auto r = parseView(*text);
    if (!r) return r.error();
    s.view = core::Box<2>{};
    s.view->add(core::Vec2(r->x0, r->y0));
    s.view->add(core::Vec2(r->x1, r->y1));
  }
  return s;
}

/// One picture to draw: its input, its output and how. `settings` holds the message of a job whose own options
/// are wrong: that job fails alone.
struct Job {
  std::string input;  ///< A path, or "-" for stdin.
  std::string output;
  core::Result<PictureSettings> settings = PictureSettings{};
};

/// The options given on the command line, overridden by a job's own (its values replace them, its layers add).
cli::ParsedArgs withJobOptions(cli::ParsedArgs shared, const cli::ParsedArgs& own) {
  for (const auto& [name, value] : own.values) shared.values[name] = value;
  shared.flags.insert(own.flags.begin(), own.flags.end());
  return shared;
}

/// The jobs of a --jobs list: one per line that is not blank, INPUT<TAB>OUT.png[<TAB>options].
core::Result<std::vector<Job>> readJobList(const std::string& text, const cli::ParsedArgs& shared) {
  std::vector<Job> jobs;
  std::istringstream lines(text);
  int number = 0;
  for (std::string line; std::getline(lines, line);) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t") == std::string::npos) continue;
    const auto tab = line.find('\t');
    if (tab == std::string::npos || tab == 0 || tab + 1 == line.size() || line[tab + 1] == '\t')
      return core::Error{"--jobs line " + std::to_string(number) + ": expected INPUT<TAB>OUT.png[<TAB>options]"};
    const auto tab2 = line.find('\t', tab + 1);
    Job job{line.substr(0, tab), line.substr(tab + 1, tab2 == std::string::npos ? std::string::npos : tab2 - tab - 1)};
    std::vector<std::string> words;
    if (tab2 != std::string::npos) {
      std::istringstream options(line.substr(tab2 + 1));
      for (std::string word; options >> word;) words.push_back(word);
    }
    auto own = cli::parseArgs(words, kPictureOptions, kLayerFlags);
    if (!own) {
      job.settings = own.error();
    } else if (own->help || !own->positional.empty()) {
      job.settings = core::Error{"a job's options are render's options for one picture, not '" +
                                 (own->help ? std::string("--help") : core::excerpt(own->positional[0])) + "'"};
    } else {
      job.settings = pictureSettings(withJobOptions(shared, *own));
    }
    jobs.push_back(std::move(job));
  }
  return jobs;
}

/// The jobs of the command line: the k-th -o (or --output) belongs to the k-th INPUT; no INPUT reads stdin.
core::Result<std::vector<Job>> commandLineJobs(const cli::ParsedArgs& args) {
  std::vector<std::string> outputs;
  for (const auto& [name, value] : args.everyValue)
    if (name == "o" || name == "output") outputs.push_back(value);
  if (outputs.empty()) return core::Error{"-o OUT.png is required"};
  for (const std::string& o : outputs)
    if (o.empty()) return core::Error{"-o wants a file name, not ''"};
  std::vector<std::string> inputs = args.positional;
  if (inputs.empty() && outputs.size() == 1) inputs.push_back("-");
  if (inputs.size() != outputs.size())
    return core::Error{"expected one -o OUT.png for each INPUT, got " + std::to_string(inputs.size()) + " inputs and " +
                       std::to_string(outputs.size()) + " outputs"};
  auto settings = pictureSettings(args);
  if (!settings) return settings.error();
  std::vector<Job> jobs;
  for (std::size_t k = 0; k < inputs.size(); ++k) jobs.push_back({inputs[k], outputs[k], *settings});
  return jobs;
}

/// A picture ready for GL: its geometry, and the panels ImGui draws over it (in editor style).
struct PreparedPicture {
  render::PreparedFrame frame;
  OverlayPanels panels;
  float uiScale = 1.0f;
};

/// Reads the job's input and builds its frame, the picture's geometry, and its panels: all of its work but
/// GL's. Errors are input errors.
core::Result<PreparedPicture> preparePicture(const Job& job, const cli::Verb& verb) {
  if (!job.settings) return job.settings.error();
  const PictureSettings& s = *job.settings;
  auto text = verb.read(job.input);
  if (!text) return text.error();
  auto opened = core::openInput(*text);
  if (!opened) return opened.error();
  *text = std::string();  // The input's text is not needed any more.
  const core::Document& doc = opened->document;
  const SceneBuilder builder(doc, s.scene);

  const core::Box<2> stored = [&] {
    core::Box<2> box;
    box.add(core::Vec2(doc.view.x0, doc.view.y0));
    box.add(core::Vec2(doc.view.x1, doc.view.y1));
    return box;
  }();
  core::Box<2> world;
  const char* whose = "--view";
  if (s.view) {
    world = *s.view;
  } else if (s.scene.editorStyle && opened->kind == core::InputKind::Document) {
    world = stored;
    whose = "the document's view";
  } else {
    world = core::withViewMargin(builder.bounds());
    whose = "the drawing's extent";
    if (world.empty()) world = stored;
  }
  const render::ScreenRect canvas{0.0, 0.0, static_cast<double>(s.size.width), static_cast<double>(s.size.height)};
  // The View clamps its scale so zooming can never reach 0 or infinity; a rectangle beyond that range would
  // silently show another one than asked for (a blank or dot-sized picture).
  if (!render::View::canFit(world, canvas)) {
    char message[240];
    std::snprintf(message, sizeof message,
                  "%s needs %g pixels per world unit at %dx%d; the renderer supports %g to %g (give --view)", whose,
                  render::View::scaleToFit(world, canvas), s.size.width, s.size.height, render::View::kMinScale,
                  render::View::kMaxScale);
    return core::Error{message};
  }
  // The scene for that view only: what is off the picture or finer than its pixels is left out or merged.
  const render::View view = render::View::fitting(world, canvas);
  const render::Scene scene = builder.build(SceneView{view, 1.0});
  PreparedPicture picture;
  render::Renderer::prepare(scene, view, s.size, 1.0, picture.frame);
  if (s.scene.editorStyle) picture.panels = overlayPanels(doc, &view);
  picture.uiScale = s.scene.uiScale;
  return picture;
}

/// The message of an exception that fails a job: out of memory says so.
std::string failureOf(const std::exception& e) {
  if (dynamic_cast<const std::bad_alloc*>(&e) != nullptr) return "out of memory";
  return std::string("internal error: ") + e.what();
}

/// What a failed job gives: an input error (2) outweighs an environment error (1).
int worse(int code, int failure) {
  return code == 2 || failure == 2 ? 2 : 1;
}

/// The memory a picture of `size` still needs to be drawn and written, 4 bytes a pixel for each of: the
/// context's buffer and Mesa's colour buffer (unless the context already has that size), and the copy being
/// compressed (the PNG itself is a small fraction of that).
std::uint64_t pictureBytes(render::Size size, bool contextHasIt) {
  const std::uint64_t pixels = static_cast<std::uint64_t>(size.width) * static_cast<std::uint64_t>(size.height);
  return (contextHasIt ? 4 : 12) * pixels;
}

/// None when a picture of `size` can be drawn with the memory there is now (what is held already, such as a
/// picture still being written, counts as used); else why not, in so many words.
std::optional<std::string> tooLarge(render::Size size, bool contextHasIt) {
  const std::uint64_t needed = pictureBytes(size, contextHasIt), available = render::allocatableBytes();
  if (needed <= available) return std::nullopt;
  char message[200];
  std::snprintf(message, sizeof message, "picture too large: %dx%d needs about %.2g GB, and %.2g GB can be allocated",
                size.width, size.height, static_cast<double>(pictureBytes(size, false)) / 1e9,
                static_cast<double>(available) / 1e9);
  return message;
}

/// Compresses a drawn picture (RGBA rows, bottom-first, as the context holds them) and writes it to `output`,
/// or to `out` for "-". The message of a failure; none on success.
std::optional<std::string> writePicture(std::vector<std::uint8_t> rgba, render::Size size, const std::string& output,
                                        std::ostream& out) {
  const render::RgbaPixels pixels{rgba.data(), size.width, size.height, /*bottomFirst=*/true};
  if (output == "-") {
    out << render::encodePng(pixels) << std::flush;
    if (!out) return "cannot write the picture to standard output";
    return std::nullopt;
  }
  if (auto written = render::writePng(pixels, output); !written) return written.error().message;
  return std::nullopt;
}

int renderJobs(const std::vector<Job>& jobs, const cli::Verb& verb) {
  const bool many = jobs.size() > 1;
  auto failJob = [&](std::size_t k, const std::string& message, int code) {
    return many ? verb.fail("job " + std::to_string(k + 1) + " (" + core::excerpt(jobs[k].input, core::kMaxPathChars) +
                                "): " + message,
                            code)
                : verb.fail(message, code);
  };
  auto prepare = [&](std::size_t k) {
    return std::async(std::launch::async, preparePicture, std::cref(jobs[k]), std::cref(verb));
  };

  // GL is set up here while the first input is read, unless the process runs under an address-space limit:
  // then Mesa, which dies of a signal when its mappings fail, makes them before this process's own.
  std::future<core::Result<PreparedPicture>> next;
  const bool glFirst = render::addressSpaceLimited();
  if (!glFirst) next = prepare(0);
  // The context's size is the first valid job's that fits in memory; others resize it.
  render::Size size{1, 1};
  for (const Job& job : jobs) {
    if (job.settings && !tooLarge(job.settings->size, false)) {
      size = job.settings->size;
      break;
    }
  }
  auto context = render::OsMesaContext::create(size);
  if (!context) return verb.fail("no offscreen GL context: " + context.error().message, 1);
  auto renderer = render::Renderer::create();
  if (!renderer) return verb.fail("cannot set up the renderer: " + renderer.error().message, 1);
  if (glFirst) next = prepare(0);
  OverlayPanelPass panels;  // Destroyed before the context, which its GL objects live on.

  // Three stages overlap: while this thread draws job k, one task builds job k+1's geometry and another
  // compresses and writes job k-1's picture (a copy of the buffer, which the next draw overwrites).
  int code = 0;
  std::future<std::optional<std::string>> writing;
  std::size_t writingJob = 0;
  auto finishWriting = [&] {
    if (!writing.valid()) return;
    try {
      if (const auto failed = writing.get()) code = worse(code, failJob(writingJob, *failed, 1));
    } catch (const std::exception& e) {  // Out of memory while compressing.
      code = worse(code, failJob(writingJob, failureOf(e), 1));
    }
  };
  for (std::size_t k = 0; k < jobs.size(); ++k) {
    std::optional<core::Result<PreparedPicture>> picture;
    std::optional<std::pair<std::string, int>> failure;  // This job's message and exit code.
    try {
      picture = next.get();
    } catch (const std::exception& e) {  // Out of memory and the like, on the preparing thread.
      failure = {failureOf(e), 1};
    }
    std::vector<std::uint8_t> drawn;
    render::Size drawnSize;
    try {  // Out of memory and the like on this thread fail this job alone.
      if (k + 1 < jobs.size()) next = prepare(k + 1);
      if (picture && !*picture) failure = {picture->error().message, 2};
      if (picture && *picture) {
        const render::PreparedFrame& frame = (*picture)->frame;
        // Mesa cannot be asked to fail gracefully when memory runs out: it would die of a signal. So the memory
        // is looked at first, once more after the previous picture's write has let go of its memory.
        const bool sameSize = frame.framebuffer == (*context)->framebufferSize();
        std::optional<std::string> why = tooLarge(frame.framebuffer, sameSize);
        if (why && writing.valid()) {
          finishWriting();
          why = tooLarge(frame.framebuffer, sameSize);
        }
        core::Status ready = core::Ok{};
        if (why) {
          ready = core::Error{*why};
        } else if (!sameSize) {
          ready = (*context)->resize(frame.framebuffer);
        }
        if (ready) ready = (*renderer)->draw(frame);
        if (ready) ready = panels.draw((*picture)->panels, frame.framebuffer, (*picture)->uiScale);
        if (!ready) {
          failure = {ready.error().message, 1};
        } else {
          (*context)->present();
          drawnSize = frame.framebuffer;
          const std::uint8_t* rgba = (*context)->pixels();
          drawn.assign(rgba, rgba + static_cast<std::size_t>(drawnSize.width) * drawnSize.height * 4);
        }
      }
    } catch (const std::exception& e) {
      failure = {failureOf(e), 1};
    }
    finishWriting();  // Job k-1's, so that messages come in job order.
    if (failure) {
      code = worse(code, failJob(k, failure->first, failure->second));
      continue;
    }
    try {
      writing = std::async(std::launch::async, writePicture, std::move(drawn), drawnSize, std::cref(jobs[k].output),
                           std::ref(verb.out()));
      writingJob = k;
    } catch (const std::exception& e) {  // No thread to be had.
      code = worse(code, failJob(k, failureOf(e), 1));
    }
  }
  finishWriting();
  return code;
}

int renderVerb(const std::vector<std::string>& args, std::istream& in, std::ostream& out, std::ostream& err) {
  cli::Verb verb("render", kRenderUsage, in, out, err);
  std::set<std::string> valued = kPictureOptions;
  valued.insert({"o", "output", "jobs"});
  auto parsed = verb.parse(args, valued, kLayerFlags);
  if (!parsed) return verb.exitCode();

  core::Result<std::vector<Job>> jobs = std::vector<Job>{};
  if (auto list = parsed->value("jobs")) {
    if (!parsed->positional.empty() || parsed->value("o") || parsed->value("output"))
      return verb.fail("--jobs LIST names every input and output; give no INPUT or -o beside it");
    if (auto shared = pictureSettings(*parsed); !shared) return verb.fail(shared.error().message);
    auto text = verb.read(*list);
    if (!text) return verb.fail(text.error().message);
    jobs = readJobList(*text, *parsed);
    if (jobs && *list == "-") {
      for (const Job& job : *jobs)
        if (job.input == "-") return verb.fail("--jobs - reads the list from stdin; no job can read its input there");
    }
  } else {
    jobs = commandLineJobs(*parsed);
  }
  if (!jobs) return verb.fail(jobs.error().message);
  if (jobs->empty()) return verb.fail("--jobs LIST holds no job");
  int readingStdin = 0, writingStdout = 0;
  for (const Job& job : *jobs) {
    readingStdin += job.input == "-";
    writingStdout += job.output == "-";
  }
  if (readingStdin > 1) return verb.fail("only one job can read its input from stdin ('-')");
  if (writingStdout > 1) return verb.fail("only one job can write its picture to stdout ('-o -')");
  return renderJobs(*jobs, verb);
}

}  // namespace

int runRenderVerb(const std::vector<std::string>& args, std::istream& in, std::ostream& out, std::ostream& err) {
  try {
    return renderVerb(args, in, out, err);
  } catch (const std::exception& e) {  // Out of memory and the like; as the other verbs.
    err << "render: " << failureOf(e) << "\n";
    return 1;
  }
}

}  // namespace continuum::app
