#include "render/image.hpp"

#include <cassert>
#include <cstdint>
#include <cstring>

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

}  // namespace

core::Status writePng(const Image& image, const std::string& path) {
  assert(image.rgb.size() == static_cast<std::size_t>(image.width) * image.height * 3);
  // 8-bit RGB, every row with filter 2 ("Up": the difference to the row above), deflated by zlib at level 1.
  // Pictures of curves are mostly background, so Up turns nearly every byte into 0 and the fastest level
  // already compresses them ~50x; stb's encoder (all five filters per row, its own deflate) took ~0.1 s for
  // 1600 x 1000 where this takes a few ms.
  const std::size_t row = static_cast<std::size_t>(image.width) * 3;
  std::string filtered;
  filtered.resize((row + 1) * static_cast<std::size_t>(image.height));
  for (int y = 0; y < image.height; ++y) {
    char* dst = filtered.data() + y * (row + 1);
    const std::uint8_t* cur = image.rgb.data() + y * row;
    dst[0] = 2;
    if (y == 0) {
      std::memcpy(dst + 1, cur, row);
    } else {
      const std::uint8_t* up = cur - row;
      for (std::size_t i = 0; i < row; ++i) dst[1 + i] = static_cast<char>(static_cast<std::uint8_t>(cur[i] - up[i]));
    }
  }
  uLongf packedSize = compressBound(static_cast<uLong>(filtered.size()));
  std::string packed(packedSize, '\0');
  if (compress2(reinterpret_cast<Bytef*>(packed.data()), &packedSize, reinterpret_cast<const Bytef*>(filtered.data()),
                static_cast<uLong>(filtered.size()), 1) != Z_OK) {
    return core::Error{"cannot encode PNG for " + path};
  }
  packed.resize(packedSize);
  std::string header;
  putBigEndian(header, static_cast<std::uint32_t>(image.width));
  putBigEndian(header, static_cast<std::uint32_t>(image.height));
  header += std::string("\x08\x02\x00\x00\x00", 5);  // 8 bits, RGB, deflate, adaptive filtering, no interlace.
  std::string png("\x89PNG\r\n\x1a\n", 8);
  putChunk(png, "IHDR", header);
  putChunk(png, "IDAT", packed);
  putChunk(png, "IEND", std::string());
  return core::writeFileAtomic(path, png);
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
