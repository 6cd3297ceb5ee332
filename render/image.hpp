// 8-bit RGB images: reading the current framebuffer back, writing and reading PNG files.
// An Image stores rows top-first (row 0 is the top of the picture), 3 bytes per pixel. RgbaPixels borrows a
// picture held elsewhere as RGBA rows, such as an offscreen context's buffer, so that it can be written
// without first being copied. Includes no GL header.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/result.hpp"
#include "render/context.hpp"

namespace continuum::render {

using Rgb = std::array<std::uint8_t, 3>;

struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;  ///< width * height * 3 bytes, rows top-first.

  /// The pixel in column x, row y counted from the top. 0 <= x < width, 0 <= y < height.
  Rgb at(int x, int y) const;
};

/// Reads the current context's default framebuffer (size pixels from the bottom-left corner) and flips it
/// so that row 0 is the top. Call after drawing and before presenting (a window's back buffer).
Image readFramebuffer(Size size);

/// A borrowed picture of 8-bit RGBA pixels, width * 4 bytes per row, rows top-first or bottom-first (GL's
/// order, an OsMesaContext's buffer). Alpha is ignored when written.
struct RgbaPixels {
  const std::uint8_t* data = nullptr;
  int width = 0;
  int height = 0;
  bool bottomFirst = false;
};

/// Writes an 8-bit RGB PNG (every row with filter 2, "Up"; zlib's deflate) atomically (core::writeFileAtomic).
/// Fails with a message naming the path.
core::Status writePng(const Image& image, const std::string& path);
/// The same for a borrowed RGBA picture; its rows are filtered and compressed one at a time, so writing
/// needs no copy of the picture.
core::Status writePng(const RgbaPixels& pixels, const std::string& path);
/// The bytes of that PNG file, for writing elsewhere (`render -o -` writes them to stdout).
std::string encodePng(const RgbaPixels& pixels);

/// Reads any PNG (or other format stb_image knows) as 8-bit RGB. Fails with a message naming the path.
core::Result<Image> readPng(const std::string& path);

}  // namespace continuum::render
