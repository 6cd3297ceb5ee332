#include "render/image.hpp"

#include <cassert>
#include <cstring>

#include <glad/gl.h>
#include <stb_image.h>
#include <stb_image_write.h>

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

core::Status writePng(const Image& image, const std::string& path) {
  assert(image.rgb.size() == static_cast<std::size_t>(image.width) * image.height * 3);
  std::string png;
  const auto append = [](void* context, void* data, int size) {
    static_cast<std::string*>(context)->append(static_cast<const char*>(data), static_cast<std::size_t>(size));
  };
  // Mostly white pictures compress well at any level; stb's deflate at its default level 8 costs ~0.1 s
  // for 1600 x 1000, at level 2 a fraction of that for files ~10 % larger. Filter 0 per row is chosen
  // by stb's heuristic (-1) either way.
  stbi_write_png_compression_level = 2;
  if (stbi_write_png_to_func(append, &png, image.width, image.height, 3, image.rgb.data(), image.width * 3) == 0) {
    return core::Error{"cannot encode PNG for " + path};
  }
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
