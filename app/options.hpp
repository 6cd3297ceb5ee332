// The editor's command line (FORMAT.md "The editor's command line"):
//   continuum [DOC] [--size WxH] [--view x0,y0,x1,y1] [--presentation] [--offscreen OUT.png]
// and the frame-time benchmark's testing aids, --naive-canvas and --frame-log FILE.
// Option values may begin with '-' (`--view -1.5,-1,1.5,1`) and `--opt=value` works too. Pure parsing:
// includes no GL, GLFW or ImGui header.
#pragma once

#include <optional>
#include <span>
#include <string>

#include "app/ui_style.hpp"
#include "core/document.hpp"
#include "core/result.hpp"
#include "render/context.hpp"

namespace continuum::app {

struct EditorOptions {
  std::optional<std::string> document;  ///< DOC; "-" reads standard input.
  render::Size size{1200, 800};         ///< Window client area (screen coordinates) or offscreen pixels.
  std::optional<core::WorldRect> view;  ///< Overrides the document's stored view.
  bool presentation = false;            ///< Start with the panels hidden.
  std::optional<float> uiScale;         ///< Overrides the monitor's content scale.
  std::optional<Theme> theme;
  std::optional<std::string> offscreenPng;  ///< Testing aid: render frames offscreen, write this PNG, exit.
  int offscreenFrames = 3;                  ///< Frames rendered before the PNG is written (layout settles).
  /// Testing aid (tests/scripts/bench_frames.sh): the window draws the canvas through app::NaiveCanvas.
  bool naiveCanvas = false;
  /// Testing aid: the window writes each frame's times to this file at exit, and swaps without vsync.
  std::optional<std::string> frameLog;
  bool help = false;
};

/// `--size WxH`: whole numbers from 1 to 16384. The message names the option and the bad text.
core::Result<render::Size> parseSize(const std::string& text);
/// `--view x0,y0,x1,y1`: four finite numbers within +-1e15 with x0 < x1 and y0 < y1.
core::Result<core::WorldRect> parseView(const std::string& text);

/// Parses the editor's arguments (argv[1...], the first not being a verb). Errors are usage errors (exit 2)
/// with one line beginning "continuum: ".
core::Result<EditorOptions> parseEditorOptions(std::span<const std::string> args);

/// The editor's part of `continuum --help`.
std::string editorUsage();

}  // namespace continuum::app
