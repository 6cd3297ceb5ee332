#include "render/image.hpp"

#include <cassert>
#include <cstdint>
#include <cstring>
#include <new>
#include <string_view>

#include <glad/gl.h>
#include <stb_image.h>
#include <zlib.h>

#include "core/io/file.hpp"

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

/// One PNG chunk: length, type, data, CRC-32 of type and data.
void putChunk(std::string& out, const char* type, std::string_view data) {
  putBigEndian(out, static_cast<std::uint32_t>(data.size()));
  const std::size_t start = out.size();
  out.append(type, 4);
  out += data;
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

  /// Row y counted from the top.
  const std::uint8_t* row(int y) const {
    const auto stride = static_cast<std::size_t>(width) * channels;
    return data + stride * static_cast<std::size_t>(bottomFirst ? height - 1 - y : y);
  }
};

/// The zlib stream of the rows, each with filter 2 ("Up": the difference to the row above; the top row as
/// it is). A picture of curves is mostly background, which the filter turns into runs of zeros; zlib's
/// Z_RLE strategy looks for runs only: on such rows about as small as its default strategy, and much faster.
std::string compressRows(const PixelRows& rows) {
  z_stream z{};
  if (deflateInit2(&z, Z_DEFAULT_COMPRESSION, Z_DEFLATED, 15, 8, Z_RLE) != Z_OK) throw std::bad_alloc();
  std::string out;
  std::uint8_t chunk[1 << 16];
  // Hands zlib what is in z.next_in and keeps what it writes, until it has taken all (and, with Z_FINISH,
  // written all it holds).
  auto pump = [&](int flush) {
    do {
      z.next_out = chunk;
      z.avail_out = sizeof chunk;
      deflate(&z, flush);
      out.append(reinterpret_cast<const char*>(chunk), sizeof chunk - z.avail_out);
    } while (z.avail_out == 0);
  };
  const auto width = static_cast<std::size_t>(rows.width);
  const auto channels = static_cast<std::size_t>(rows.channels);
  std::vector<std::uint8_t> filtered(1 + width * 3);
  filtered[0] = 2;
  std::uint8_t* f = filtered.data() + 1;
  for (int y = 0; y < rows.height; ++y) {
    const std::uint8_t* cur = rows.row(y);
    const std::uint8_t* up = y > 0 ? rows.row(y - 1) : nullptr;
    for (std::size_t x = 0; x < width; ++x) {
      for (std::size_t c = 0; c < 3; ++c) {
        const std::size_t i = channels * x + c;
        f[3 * x + c] = static_cast<std::uint8_t>(up != nullptr ? cur[i] - up[i] : cur[i]);
      }
    }
    z.next_in = filtered.data();
    z.avail_in = static_cast<uInt>(filtered.size());
    pump(Z_NO_FLUSH);
  }
  pump(Z_FINISH);
  deflateEnd(&z);
  return out;
}

/// An 8-bit RGB PNG of the rows.
std::string encodeRows(const PixelRows& rows) {
  std::string header;
  putBigEndian(header, static_cast<std::uint32_t>(rows.width));
  putBigEndian(header, static_cast<std::uint32_t>(rows.height));
  header += std::string("\x08\x02\x00\x00\x00", 5);  // 8 bits, RGB, deflate, adaptive filtering, no interlace.
  const std::string idat = compressRows(rows);
  std::string png("\x89PNG\r\n\x1a\n", 8);
  png.reserve(8 + 25 + 12 + idat.size() + 12);
  putChunk(png, "IHDR", header);
  putChunk(png, "IDAT", idat);
  putChunk(png, "IEND", {});
  return png;
}

}  // namespace

core::Status writePng(const Image& image, const std::string& path) {
  assert(image.rgb.size() == static_cast<std::size_t>(image.width) * image.height * 3);
  return core::writeFileAtomic(path, encodeRows({image.rgb.data(), image.width, image.height, 3, false}));
}

std::string encodePng(const RgbaPixels& pixels) {
  assert(pixels.data != nullptr || pixels.width * pixels.height == 0);
  return encodeRows({pixels.data, pixels.width, pixels.height, 4, pixels.bottomFirst});
}

core::Status writePng(const RgbaPixels& pixels, const std::string& path) {
  return core::writeFileAtomic(path, encodePng(pixels));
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
