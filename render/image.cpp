#include "render/image.hpp"

#include <cassert>
#include <cstdint>
#include <cstring>
#include <future>
#include <initializer_list>
#include <string_view>

#include <glad/gl.h>
#include <stb_image.h>
#include <zlib.h>

#include "core/io/file.hpp"
#include "render/deflate.hpp"

namespace continuum::render {

Rgb Image::at(int x, int y) const {
  assert(x >= 0 && x < width && y >= 0 && y < height);
  const std::size_t i = (static_cast<std::size_t>(y) * width + x) * 3;
  return {rgb[i], rgb[i + 1], rgb[i + 2]};
}

Image readFramebuffer(Size size) {
  Image image{size.width, size.height, {}};
  const std::size_t row = static_cast<std::size_t>(size.width) * 3;
  std::vector<std::uint8_t> bottomFirst(row * size.height);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glPixelStorei(GL_PACK_ROW_LENGTH, 0);
  glReadPixels(0, 0, size.width, size.height, GL_RGB, GL_UNSIGNED_BYTE, bottomFirst.data());
  image.rgb.resize(bottomFirst.size());
  for (int y = 0; y < size.height; ++y) {
    std::memcpy(image.rgb.data() + row * y, bottomFirst.data() + row * (size.height - 1 - y), row);
  }
  return image;
}

namespace {

void putBigEndian(std::string& out, std::uint32_t v) {
  const char bytes[4] = {static_cast<char>(v >> 24), static_cast<char>(v >> 16), static_cast<char>(v >> 8),
                         static_cast<char>(v)};
  out.append(bytes, 4);
}

/// One PNG chunk: length, type, data (the pieces, each copied once), CRC-32 of type and data.
void putChunk(std::string& out, const char* type, std::initializer_list<std::string_view> data) {
  std::size_t length = 0;
  for (const std::string_view piece : data) length += piece.size();
  putBigEndian(out, static_cast<std::uint32_t>(length));
  const std::size_t start = out.size();
  out.append(type, 4);
  for (const std::string_view piece : data) out += piece;
  const auto* bytes = reinterpret_cast<const Bytef*>(out.data() + start);
  putBigEndian(out, static_cast<std::uint32_t>(crc32(0L, bytes, static_cast<uInt>(out.size() - start))));
}

/// The rows of a picture to be written: `channels` bytes a pixel (3: RGB; 4: RGBA, alpha not written).
struct PixelRows {
  const std::uint8_t* data = nullptr;
  int width = 0;
  int height = 0;
  int channels = 3;
  bool bottomFirst = false;

  std::size_t stride() const { return static_cast<std::size_t>(width) * channels; }
  /// Row y counted from the top.
  const std::uint8_t* row(int y) const {
    return data + stride() * static_cast<std::size_t>(bottomFirst ? height - 1 - y : y);
  }
};

/// A part of a zlib stream's deflate data.
struct DeflatedRows {
  std::string bytes;
  std::uint32_t adler = 1;   ///< Adler-32 of the filtered rows.
  std::uint64_t length = 0;  ///< Bytes of filtered rows.
};

/// Rows [y0, y1) with filter 2 ("Up": the difference to the row above, the row above y0 included; for the
/// top row the row itself), straight from the picture into the stream: a row equal to the one above — most
/// of a picture of curves — is a run of zeros and is not even subtracted. (RGBA rows that differ in alpha
/// only are subtracted the long way.)
DeflatedRows deflateRows(const PixelRows& rows, int y0, int y1, bool last) {
  const std::size_t row = static_cast<std::size_t>(rows.width) * 3;
  const int channels = rows.channels;
  // Pictures of curves come to 1-10 % of their filtered size; beyond the reserve the stream grows as usual.
  RunLengthDeflate stream(last, (row + 1) * static_cast<std::size_t>(y1 - y0) / 10 + 64);
  std::vector<std::uint8_t> filtered(row + 1);
  filtered[0] = 2;
  std::uint8_t* f = filtered.data() + 1;
  for (int y = y0; y < y1; ++y) {
    const std::uint8_t* cur = rows.row(y);
    const std::uint8_t* up = y > 0 ? rows.row(y - 1) : nullptr;
    if (up != nullptr && std::memcmp(cur, up, rows.stride()) == 0) {
      stream.putRun(2, 1);
      stream.putRun(0, row);
      continue;
    }
    if (up == nullptr) {
      for (int x = 0; x < rows.width; ++x)
        for (int c = 0; c < 3; ++c) f[3 * x + c] = cur[channels * x + c];
    } else if (channels == 4) {
      for (int x = 0; x < rows.width; ++x)
        for (int c = 0; c < 3; ++c) f[3 * x + c] = static_cast<std::uint8_t>(cur[4 * x + c] - up[4 * x + c]);
    } else {
      for (std::size_t i = 0; i < row; ++i) f[i] = static_cast<std::uint8_t>(cur[i] - up[i]);
    }
    stream.put(filtered.data(), filtered.size());
  }
  DeflatedRows out;
  out.adler = stream.adler();
  out.length = stream.length();
  out.bytes = std::move(stream).finish();
  return out;
}

/// An 8-bit RGB PNG of the rows. Pictures of curves are mostly background, which the Up filter turns into
/// runs of zeros: 1600 x 1000 compresses ~150x. The top and bottom halves are compressed on two threads as
/// raw deflate streams and joined in one zlib stream (the Adler-32s combined).
std::string encodePng(const PixelRows& rows) {
  const int split = rows.height >= 64 ? rows.height / 2 : 0;
  std::future<DeflatedRows> top;
  if (split > 0) top = std::async(std::launch::async, [&] { return deflateRows(rows, 0, split, false); });
  const DeflatedRows bottom = deflateRows(rows, split, rows.height, true);
  const DeflatedRows first = split > 0 ? top.get() : DeflatedRows{};
  std::string header;
  putBigEndian(header, static_cast<std::uint32_t>(rows.width));
  putBigEndian(header, static_cast<std::uint32_t>(rows.height));
  header += std::string("\x08\x02\x00\x00\x00", 5);  // 8 bits, RGB, deflate, adaptive filtering, no interlace.
  std::string adler;
  putBigEndian(adler, static_cast<std::uint32_t>(
                          adler32_combine(first.adler, bottom.adler, static_cast<z_off_t>(bottom.length))));
  std::string png("\x89PNG\r\n\x1a\n", 8);
  png.reserve(8 + 25 + 12 + 2 + first.bytes.size() + bottom.bytes.size() + 4 + 12);
  putChunk(png, "IHDR", {header});
  // The zlib stream: its header (deflate, 32 KB window, fastest), the two halves, the Adler-32 of the whole.
  putChunk(png, "IDAT", {std::string_view("\x78\x01", 2), first.bytes, bottom.bytes, adler});
  putChunk(png, "IEND", {});
  return png;
}

}  // namespace

core::Status writePng(const Image& image, const std::string& path) {
  assert(image.rgb.size() == static_cast<std::size_t>(image.width) * image.height * 3);
  return core::writeFileAtomic(path, encodePng({image.rgb.data(), image.width, image.height, 3, false}));
}

core::Status writePng(const RgbaPixels& pixels, const std::string& path) {
  assert(pixels.data != nullptr || pixels.width * pixels.height == 0);
  return core::writeFileAtomic(path, encodePng({pixels.data, pixels.width, pixels.height, 4, pixels.bottomFirst}));
}

core::Result<Image> readPng(const std::string& path) {
  int width = 0;
  int height = 0;
  int channels = 0;
  unsigned char* data = stbi_load(path.c_str(), &width, &height, &channels, 3);
  if (data == nullptr) {
    const char* why = stbi_failure_reason();
    return core::Error{"cannot read image " + path + ": " + (why != nullptr ? why : "unknown error")};
  }
  Image image{width, height, std::vector<std::uint8_t>(data, data + static_cast<std::size_t>(width) * height * 3)};
  stbi_image_free(data);
  return image;
}

}  // namespace continuum::render
