// PNG writing (render/image.hpp), checked from the outside: the file is taken apart by hand (signature,
// chunks and their CRC-32s), its IDAT inflated by zlib (which verifies the stream's Adler-32), every row's
// filter byte read (2, "Up", as the writer promises) and the rows unfiltered here, and the file decoded by
// stb_image, an independent decoder; both must give back every pixel.
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <zlib.h>

#include "render/image.hpp"

namespace continuum::render {
namespace {

std::string outputPath(const std::string& name) {
  return std::string(CONTINUUM_RENDER_OUTPUT_DIR) + "/" + name;
}

std::string readBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::uint32_t bigEndian(const std::string& s, std::size_t at) {
  return (std::uint32_t{static_cast<std::uint8_t>(s[at])} << 24) |
         (std::uint32_t{static_cast<std::uint8_t>(s[at + 1])} << 16) |
         (std::uint32_t{static_cast<std::uint8_t>(s[at + 2])} << 8) |
         std::uint32_t{static_cast<std::uint8_t>(s[at + 3])};
}

/// A picture with long runs of background (as pictures of curves have), curves of noise and a gradient,
/// bands of rows equal to the row above, and rows of runs of equal bytes of every length from 1 to 300
/// (beyond deflate's longest copy, 258 bytes).
Image testImage(int width, int height, unsigned seed) {
  std::mt19937 rng(seed);
  Image image{width, height, std::vector<std::uint8_t>(static_cast<std::size_t>(width) * height * 3, 255)};
  const std::size_t row = static_cast<std::size_t>(width) * 3;
  for (int y = 0; y < height; ++y) {
    std::uint8_t* line = image.rgb.data() + static_cast<std::size_t>(y) * row;
    if (y % 23 >= 10 && y % 23 < 16) continue;  // Background, equal to the row above from the second on.
    if (y % 23 == 16) {
      std::size_t at = 0;
      for (std::size_t run = 1; at < row; run = run % 300 + 1) {
        const auto value = static_cast<std::uint8_t>(run % 2 == 0 ? 7 : 200 + run % 50);
        for (std::size_t i = 0; i < run && at < row; ++i) line[at++] = value;
      }
      continue;
    }
    for (int x = 0; x < width; ++x) {
      std::uint8_t* p = line + static_cast<std::size_t>(x) * 3;
      if ((x + 3 * y) % 17 < 3) {
        for (int c = 0; c < 3; ++c) p[c] = static_cast<std::uint8_t>(rng());
      } else if (y % 9 == 4) {
        p[0] = static_cast<std::uint8_t>(x);
        p[1] = static_cast<std::uint8_t>(y);
        p[2] = static_cast<std::uint8_t>(x ^ y);
      }
    }
  }
  return image;
}

/// Takes the PNG apart: checks signature, IHDR, every chunk's CRC, inflates the IDATs with zlib and undoes
/// the filters (all five kinds). Returns the RGB rows top-first; `filters` gets each row's filter byte.
std::vector<std::uint8_t> decodeByHand(const std::string& png, int& width, int& height, std::vector<int>& filters) {
  EXPECT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  std::string idat;
  std::size_t at = 8;
  bool ended = false;
  while (at + 12 <= png.size() && !ended) {
    const std::uint32_t length = bigEndian(png, at);
    const std::string type = png.substr(at + 4, 4);
    const std::string data = png.substr(at + 8, length);
    const auto crc = static_cast<std::uint32_t>(
        crc32(0L, reinterpret_cast<const Bytef*>(png.data() + at + 4), static_cast<uInt>(length + 4)));
    EXPECT_EQ(bigEndian(png, at + 8 + length), crc) << "CRC of chunk " << type;
    if (type == "IHDR") {
      width = static_cast<int>(bigEndian(data, 0));
      height = static_cast<int>(bigEndian(data, 4));
      EXPECT_EQ(data.substr(8), std::string("\x08\x02\x00\x00\x00", 5)) << "8-bit RGB, no interlace";
    } else if (type == "IDAT") {
      idat += data;
    } else if (type == "IEND") {
      ended = true;
    }
    at += 12 + length;
  }
  EXPECT_TRUE(ended);
  EXPECT_EQ(at, png.size());
  const std::size_t row = static_cast<std::size_t>(width) * 3;
  std::vector<std::uint8_t> raw((row + 1) * height);
  uLongf rawSize = raw.size();
  EXPECT_EQ(uncompress(raw.data(), &rawSize, reinterpret_cast<const Bytef*>(idat.data()), idat.size()), Z_OK)
      << "zlib stream (and its Adler-32)";
  EXPECT_EQ(rawSize, raw.size());
  std::vector<std::uint8_t> rgb(row * height);
  for (int y = 0; y < height; ++y) {
    const std::uint8_t filter = raw[y * (row + 1)];
    filters.push_back(filter);
    const std::uint8_t* in = raw.data() + y * (row + 1) + 1;
    std::uint8_t* out = rgb.data() + y * row;
    const std::uint8_t* up = y > 0 ? out - row : nullptr;
    for (std::size_t i = 0; i < row; ++i) {
      const int a = i >= 3 ? out[i - 3] : 0, b = up ? up[i] : 0, c = (up && i >= 3) ? up[i - 3] : 0;
      int predicted = 0;
      switch (filter) {
        case 0:
          predicted = 0;
          break;
        case 1:
          predicted = a;
          break;
        case 2:
          predicted = b;
          break;
        case 3:
          predicted = (a + b) / 2;
          break;
        case 4: {
          const int p = a + b - c, pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
          predicted = (pa <= pb && pa <= pc) ? a : (pb <= pc ? b : c);
          break;
        }
        default:
          ADD_FAILURE() << "filter " << int(filter) << " in row " << y;
          break;
      }
      out[i] = static_cast<std::uint8_t>(in[i] + predicted);
    }
  }
  return rgb;
}

void expectSamePixels(const std::vector<std::uint8_t>& actual, const std::vector<std::uint8_t>& expected,
                      const char* what) {
  ASSERT_EQ(actual.size(), expected.size()) << what;
  std::size_t differ = 0;
  for (std::size_t i = 0; i < actual.size(); ++i) differ += actual[i] != expected[i];
  EXPECT_EQ(differ, 0u) << what << ": bytes that differ";
}

TEST(Png, ImagesRoundTripThroughZlibAndStb) {
  // Odd sizes, a single pixel, a single row, a single column, a picture larger than zlib's window.
  const std::pair<int, int> sizes[] = {{1, 1}, {7, 5}, {300, 1}, {1, 300}, {13, 63}, {200, 65}, {1601, 999}};
  unsigned seed = 1;
  for (const auto& [w, h] : sizes) {
    const Image image = testImage(w, h, seed++);
    const std::string path = outputPath("png_roundtrip_" + std::to_string(w) + "x" + std::to_string(h) + ".png");
    ASSERT_TRUE(writePng(image, path).ok()) << path;
    int width = 0, height = 0;
    std::vector<int> filters;
    const std::vector<std::uint8_t> byHand = decodeByHand(readBytes(path), width, height, filters);
    EXPECT_EQ(width, w);
    EXPECT_EQ(height, h);
    EXPECT_EQ(filters, std::vector<int>(static_cast<std::size_t>(h), 2)) << "filter Up on every row";
    expectSamePixels(byHand, image.rgb, "zlib + unfiltering");
    auto stb = readPng(path);
    ASSERT_TRUE(stb.ok()) << stb.error().message;
    EXPECT_EQ(stb->width, w);
    EXPECT_EQ(stb->height, h);
    expectSamePixels(stb->rgb, image.rgb, "stb_image");
  }
}

TEST(Png, RgbaPixelsAreWrittenWithoutAlphaInEitherRowOrder) {
  const int w = 321, h = 130;
  const Image expected = testImage(w, h, 42);
  std::vector<std::uint8_t> topFirst(static_cast<std::size_t>(w) * h * 4), bottomFirst(topFirst.size());
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const std::size_t from = (static_cast<std::size_t>(y) * w + x) * 3;
      const std::size_t to = (static_cast<std::size_t>(y) * w + x) * 4;
      const std::size_t flipped = (static_cast<std::size_t>(h - 1 - y) * w + x) * 4;
      for (int c = 0; c < 3; ++c) topFirst[to + c] = bottomFirst[flipped + c] = expected.rgb[from + c];
      topFirst[to + 3] = static_cast<std::uint8_t>(x * 7);  // Alpha of every value, to be ignored.
      bottomFirst[flipped + 3] = static_cast<std::uint8_t>(y * 5);
    }
  }
  for (const bool flipped : {false, true}) {
    const RgbaPixels pixels{flipped ? bottomFirst.data() : topFirst.data(), w, h, flipped};
    const std::string path = outputPath(flipped ? "png_rgba_bottom_first.png" : "png_rgba_top_first.png");
    ASSERT_TRUE(writePng(pixels, path).ok());
    int width = 0, height = 0;
    std::vector<int> filters;
    expectSamePixels(decodeByHand(readBytes(path), width, height, filters), expected.rgb, path.c_str());
    EXPECT_EQ(filters, std::vector<int>(static_cast<std::size_t>(h), 2)) << "filter Up on every row";
    EXPECT_EQ(width, w);
    EXPECT_EQ(height, h);
    auto stb = readPng(path);
    ASSERT_TRUE(stb.ok()) << stb.error().message;
    expectSamePixels(stb->rgb, expected.rgb, "stb_image");
  }
}

TEST(Png, AnUnwritablePathIsAnErrorNamingIt) {
  const Image image = testImage(4, 4, 7);
  const std::string path = outputPath("no-such-directory/picture.png");
  const core::Status written = writePng(image, path);
  ASSERT_FALSE(written.ok());
  EXPECT_NE(written.error().message.find(path), std::string::npos) << written.error().message;
}

}  // namespace
}  // namespace continuum::render
