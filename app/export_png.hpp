// Export PNG (Ctrl+Shift+E): the canvas as a picture. It runs this very executable's `render` verb on the
// document as it stands, with --editor-style at the canvas's size and view, so the picture is by
// construction what `continuum render DOC --editor-style --size WxH --view ...` draws (the editor's
// selection and hover are not part of it). Linux: the executable is found through /proc/self/exe.
#pragma once

#include <string>
#include <vector>

#include "core/document.hpp"
#include "core/result.hpp"
#include "render/context.hpp"

namespace continuum::app {

struct ExportRequest {
  core::Document document;  ///< Its view is the world rectangle the picture shows.
  render::Size size;        ///< Pixels.
  float uiScale = 1.0f;     ///< `render --ui-scale`.
  bool grid = true;         ///< False: `render --no-grid`.
};

/// The arguments of the `render` run that draws `request` from `input` into `out` (after the executable).
std::vector<std::string> exportArguments(const ExportRequest& request, const std::string& input,
                                         const std::string& out);

/// Writes the picture to `out` (atomically, as `render` writes). The error is render's own message.
core::Status exportPng(const ExportRequest& request, const std::string& out);

}  // namespace continuum::app
