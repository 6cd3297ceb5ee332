#include "render/scene.hpp"

#include <cstring>

namespace continuum::render {

namespace {

int hexDigit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

}  // namespace

Rgba parseHexColour(const char* hex) {
  const Rgba black{0.0f, 0.0f, 0.0f, 1.0f};
  if (hex == nullptr || hex[0] != '#') return black;
  const std::size_t digits = std::strlen(hex + 1);
  if (digits != 6 && digits != 8) return black;
  float channel[4] = {0.0f, 0.0f, 0.0f, 1.0f};
  for (std::size_t i = 0; i < digits / 2; ++i) {
    const int hi = hexDigit(hex[1 + 2 * i]);
    const int lo = hexDigit(hex[2 + 2 * i]);
    if (hi < 0 || lo < 0) return black;
    channel[i] = static_cast<float>(hi * 16 + lo) / 255.0f;
  }
  return {channel[0], channel[1], channel[2], channel[3]};
}

}  // namespace continuum::render
