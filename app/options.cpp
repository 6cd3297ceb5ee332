#include "app/options.hpp"

#include "app/cli/args.hpp"
#include "core/excerpt.hpp"

#include <cmath>
#include <vector>

namespace continuum::app {

namespace {

constexpr int kMaxSize = 16384;
constexpr double kMaxCoordinate = 1e15;  // FORMAT.md: numbers beyond +-1e15 are input errors.

core::Error usage(const std::string& what) {
  return core::Error{"continuum: " + what + " (see continuum --help)"};
}

std::optional<int> parseSide(const std::string& text) {
  if (text.empty() || text.size() > 5) return std::nullopt;
  int v = 0;
  for (char c : text) {
    if (c < '0' || c > '9') return std::nullopt;
    v = v * 10 + (c - '0');
  }
  if (v < 1 || v > kMaxSize) return std::nullopt;
  return v;
}

}  // namespace

core::Result<render::Size> parseSize(const std::string& text) {
  const auto x = text.find('x');
  if (x == std::string::npos) return core::Error{"--size wants WxH, e.g. 1200x800, not '" + core::excerpt(text) + "'"};
  const auto w = parseSide(text.substr(0, x));
  const auto h = parseSide(text.substr(x + 1));
  if (!w || !h) {
    return core::Error{"--size wants WxH with whole numbers from 1 to " + std::to_string(kMaxSize) + ", not '" +
                       core::excerpt(text) + "'"};
  }
  return render::Size{*w, *h};
}

core::Result<core::WorldRect> parseView(const std::string& text) {
  std::vector<double> v;
  std::size_t start = 0;
  while (true) {
    const auto comma = text.find(',', start);
    const auto number =
        cli::parseNumber(text.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    if (!number || std::abs(*number) > kMaxCoordinate)  // FORMAT.md "Numbers".
      return core::Error{"--view wants four finite numbers x0,y0,x1,y1, not '" + core::excerpt(text) + "'"};
    v.push_back(*number);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  if (v.size() != 4) return core::Error{"--view wants four numbers x0,y0,x1,y1, not '" + core::excerpt(text) + "'"};
  if (!(v[0] < v[2]) || !(v[1] < v[3]))
    return core::Error{"--view needs x0 < x1 and y0 < y1, not '" + core::excerpt(text) + "'"};
  return core::WorldRect{v[0], v[1], v[2], v[3]};
}

core::Result<EditorOptions> parseEditorOptions(std::span<const std::string> args) {
  EditorOptions options;
  bool optionsEnded = false;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& arg = args[i];
    if (!optionsEnded && arg == "--") {
      optionsEnded = true;  // Everything after `--` is a document name, even "--size".
      continue;
    }
    if (optionsEnded || arg.size() < 2 || arg[0] != '-' || arg[1] != '-') {
      if (!optionsEnded && arg.size() > 1 && arg[0] == '-') return usage("unknown option " + core::excerpt(arg));
      if (options.document)
        return usage("more than one document given ('" + core::excerpt(*options.document) + "', '" +
                     core::excerpt(arg) + "')");
      options.document = arg;  // "-" is standard input.
      continue;
    }
    std::string name = arg;
    std::optional<std::string> inlineValue;
    if (const auto eq = arg.find('='); eq != std::string::npos) {
      name = arg.substr(0, eq);
      inlineValue = arg.substr(eq + 1);
    }
    const bool takesValue = name == "--size" || name == "--view" || name == "--offscreen" || name == "--frames" ||
                            name == "--ui-scale" || name == "--theme" || name == "--frame-log";
    const bool isFlag = name == "--presentation" || name == "--help" || name == "--naive-canvas";
    if (!takesValue && !isFlag) return usage("unknown option " + core::excerpt(name));
    if (isFlag) {
      if (inlineValue) return usage(core::excerpt(name) + " takes no value");
      if (name == "--help") options.help = true;
      if (name == "--presentation") options.presentation = true;
      if (name == "--naive-canvas") options.naiveCanvas = true;
      continue;
    }
    std::string value;
    if (inlineValue) {
      value = *inlineValue;
    } else {
      if (i + 1 >= args.size()) return usage(core::excerpt(name) + " needs a value");
      value = args[++i];  // Taken as is, even when it begins with '-'.
    }
    if (name == "--size") {
      auto size = parseSize(value);
      if (!size) return usage(size.error().message);
      options.size = *size;
    } else if (name == "--view") {
      auto view = parseView(value);
      if (!view) return usage(view.error().message);
      options.view = *view;
    } else if (name == "--ui-scale") {
      const auto scale = cli::parseNumber(value);
      if (!scale || !(*scale >= 0.5 && *scale <= 4.0))
        return usage("--ui-scale wants a scale from 0.5 to 4, not '" + core::excerpt(value) + "'");
      options.uiScale = static_cast<float>(*scale);
    } else if (name == "--theme") {
      if (value == "light") {
        options.theme = Theme::Light;
      } else if (value == "high-contrast") {
        options.theme = Theme::HighContrast;
      } else {
        return usage("--theme wants light or high-contrast, not '" + core::excerpt(value) + "'");
      }
    } else if (name == "--offscreen") {
      if (value.empty()) return usage("--offscreen needs a file name");
      options.offscreenPng = value;
    } else if (name == "--frames") {
      const auto frames = parseSide(value);
      if (!frames || *frames > 1000)
        return usage("--frames wants a whole number from 1 to 1000, not '" + core::excerpt(value) + "'");
      options.offscreenFrames = *frames;
    } else if (name == "--frame-log") {
      if (value.empty()) return usage("--frame-log needs a file name");
      options.frameLog = value;
    }
  }
  return options;
}

std::string editorUsage() {
  return "Editor:\n"
         "  continuum [DOC] [--size WxH] [--view x0,y0,x1,y1] [--presentation] [--ui-scale S]\n"
         "            [--theme light|high-contrast]\n"
         "    DOC             a document (*.continuum.json), or a spline or fit input (imported); - reads\n"
         "                    standard input; after -- every argument is a file name. A file that\n"
         "                    cannot be opened starts an empty document with a message.\n"
         "    --size WxH      window client area in screen coordinates (default 1200x800)\n"
         "    --view x0,y0,x1,y1\n"
         "                    world rectangle shown filling the canvas (overrides the document's view)\n"
         "    --presentation  start in presentation mode (panels hidden; F5 toggles)\n"
         "    --ui-scale S    text, glyphs and strokes S times larger (0.5 to 4; default: the monitor's\n"
         "                    content scale; 1.5 to 2 for a lecture hall; View > UI scale changes it)\n"
         "    --theme T       light (default) or high-contrast panels (View > Theme)\n"
         "  Testing aids:\n"
         "    --offscreen OUT.png [--frames N]\n"
         "                    render N frames (default 3) of the editor offscreen at --size pixels,\n"
         "                    write the last one to OUT.png and exit (1 if no offscreen GL context)\n"
         "    --naive-canvas  the window draws the canvas as a plain ImGui editor would, every curve as\n"
         "                    ImGui Bezier curves every frame (the frame-time benchmark's baseline)\n"
         "    --frame-log FILE\n"
         "                    the window swaps without waiting for vsync and writes each frame's times\n"
         "                    (ms: the whole frame, its process CPU, events, CPU work, swap) to FILE at exit\n"
         "  Keys: wheel / Ctrl+wheel / = and - zoom at the cursor; middle-drag or Space+drag pans;\n"
         "        Home or Shift+1 fits all; Shift+0 is 100 % (1 world unit = 100 pixels); F5 presentation;\n"
         "        ? help; Ctrl+Q quits.\n";
}

}  // namespace continuum::app
