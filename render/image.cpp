#include "render/image.hpp"

#include <cassert>
#include <cstdint>
#include <cstring>
#include <future>

#include <glad/gl.h>
#include <stb_image.h>
#include <zlib.h>

#include "core/io/document_io.hpp"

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
void putChunk(std::string& out, const char* type, const std::string& data) {
  putBigEndian(out, static_cast<std::uint32_t>(data.size()));
  const std::size_t start = out.size();
  out.append(type, 4);
  out += data;
  const auto* bytes = reinterpret_cast<const Bytef*>(out.data() + start);
  putBigEndian(out, static_cast<std::uint32_t>(crc32(0L, bytes, static_cast<uInt>(out.size() - start))));
}

/// Rows [y0, y1) of a picture whose rows come from `rowAt(y, scratch)`: it returns row y (width * 3 bytes),
/// either a pointer into the caller's picture or `scratch` filled with the row. Every row gets filter 2
/// ("Up": the difference to the row above, which for y0 > 0 is fetched again) and goes straight into a raw
/// deflate stream (strategy Z_RLE), so the only memory used besides the result is two rows. The stream ends
/// byte-aligned without a final block (Z_SYNC_FLUSH) unless `last`, so that parts can be concatenated.
struct DeflatedRows {
  std::string bytes;
  uLong adler = 1;   ///< Adler-32 of the filtered rows.
  uLong length = 0;  ///< Bytes of filtered rows.
  bool ok = false;
};

template <class RowAt>
DeflatedRows deflateRows(int width, int y0, int y1, bool last, const RowAt& rowAt) {
  DeflatedRows out;
  const std::size_t row = static_cast<std::size_t>(width) * 3;
  z_stream z{};
  if (deflateInit2(&z, 1, Z_DEFLATED, -15, 8, Z_RLE) != Z_OK) return out;
  out.bytes.resize(16 * 1024 + row * static_cast<std::size_t>(y1 - y0) / 64);
  std::size_t used = 0;
  // Feeds `size` bytes to zlib (flush Z_NO_FLUSH, Z_SYNC_FLUSH or Z_FINISH), growing the output as it fills.
  auto put = [&](const std::uint8_t* bytes, std::size_t size, int flush) {
    z.next_in = const_cast<Bytef*>(bytes);
    z.avail_in = static_cast<uInt>(size);
    for (;;) {
      if (used == out.bytes.size()) out.bytes.resize(out.bytes.size() * 2);
      z.next_out = reinterpret_cast<Bytef*>(out.bytes.data() + used);
      z.avail_out = static_cast<uInt>(out.bytes.size() - used);
      const int status = deflate(&z, flush);
      used = out.bytes.size() - z.avail_out;
      if (status == Z_STREAM_ERROR) return false;
      if (flush == Z_FINISH ? status == Z_STREAM_END : (z.avail_in == 0 && z.avail_out > 0)) return true;
    }
  };
  std::vector<std::uint8_t> scratch(2 * row);
  std::vector<std::uint8_t> filtered(row + 1);
  filtered[0] = 2;
  // Rows alternate between the two scratch rows by parity, so the row above stays intact.
  auto fetch = [&](int y) { return rowAt(y, scratch.data() + static_cast<std::size_t>(y % 2) * row); };
  const std::uint8_t* up = y0 > 0 ? fetch(y0 - 1) : nullptr;
  bool ok = true;
  for (int y = y0; y < y1 && ok; ++y) {
    const std::uint8_t* cur = fetch(y);
    if (up == nullptr) {
      std::memcpy(filtered.data() + 1, cur, row);
    } else {
      for (std::size_t i = 0; i < row; ++i) filtered[1 + i] = static_cast<std::uint8_t>(cur[i] - up[i]);
    }
    up = cur;
    out.adler = adler32(out.adler, filtered.data(), static_cast<uInt>(filtered.size()));
    out.length += filtered.size();
    ok = put(filtered.data(), filtered.size(), Z_NO_FLUSH);
  }
  ok = ok && put(nullptr, 0, last ? Z_FINISH : Z_SYNC_FLUSH);
  deflateEnd(&z);
  out.bytes.resize(used);
  out.ok = ok;
  return out;
}

/// An 8-bit RGB PNG of width x height pixels, rows from `rowAt` (see deflateRows; it must be safe to call
/// from two threads at once). Pictures of curves are mostly background, which the Up filter turns into runs
/// of zeros: 1600 x 1000 compresses ~100x. The top and bottom halves are compressed on two threads as raw
/// deflate streams and joined in one zlib stream (the Adler-32s combined), ~5 ms each for 1600 x 1000.
template <class RowAt>
core::Result<std::string> encodePng(int width, int height, const RowAt& rowAt, const std::string& path) {
  const int split = height >= 64 ? height / 2 : 0;
  std::future<DeflatedRows> top;
  if (split > 0) top = std::async(std::launch::async, [&] { return deflateRows(width, 0, split, false, rowAt); });
  const DeflatedRows bottom = deflateRows(width, split, height, true, rowAt);
  const DeflatedRows first = split > 0 ? top.get() : DeflatedRows{{}, 1, 0, true};
  if (!first.ok || !bottom.ok) return core::Error{"cannot encode PNG for " + path};
  std::string idat("\x78\x01", 2);  // zlib: deflate, 32 KB window, fastest.
  idat.reserve(2 + first.bytes.size() + bottom.bytes.size() + 4);
  idat += first.bytes;
  idat += bottom.bytes;
  putBigEndian(idat, static_cast<std::uint32_t>(
                         adler32_combine(first.adler, bottom.adler, static_cast<z_off_t>(bottom.length))));

  std::string header;
  putBigEndian(header, static_cast<std::uint32_t>(width));
  putBigEndian(header, static_cast<std::uint32_t>(height));
  header += std::string("\x08\x02\x00\x00\x00", 5);  // 8 bits, RGB, deflate, adaptive filtering, no interlace.
  std::string png("\x89PNG\r\n\x1a\n", 8);
  putChunk(png, "IHDR", header);
  putChunk(png, "IDAT", idat);
  putChunk(png, "IEND", std::string());
  return png;
}

core::Status writeEncoded(const core::Result<std::string>& png, const std::string& path) {
  if (!png) return png.error();
  return core::writeFileAtomic(path, *png);
}

}  // namespace

core::Status writePng(const Image& image, const std::string& path) {
  assert(image.rgb.size() == static_cast<std::size_t>(image.width) * image.height * 3);
  const std::size_t row = static_cast<std::size_t>(image.width) * 3;
  return writeEncoded(
      encodePng(
          image.width, image.height,
          [&](int y, std::uint8_t*) { return image.rgb.data() + row * static_cast<std::size_t>(y); }, path),
      path);
}

core::Status writePng(const RgbaPixels& pixels, const std::string& path) {
  assert(pixels.data != nullptr || pixels.width * pixels.height == 0);
  const std::size_t stride = static_cast<std::size_t>(pixels.width) * 4;
  auto rowAt = [&](int y, std::uint8_t* rgb) {
    const int stored = pixels.bottomFirst ? pixels.height - 1 - y : y;
    const std::uint8_t* rgba = pixels.data + stride * static_cast<std::size_t>(stored);
    for (int x = 0; x < pixels.width; ++x, rgba += 4, rgb += 3) {
      rgb[0] = rgba[0];
      rgb[1] = rgba[1];
      rgb[2] = rgba[2];
    }
    return rgb - 3 * static_cast<std::size_t>(pixels.width);
  };
  return writeEncoded(encodePng(pixels.width, pixels.height, rowAt, path), path);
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
