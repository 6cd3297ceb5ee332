#include "render/image.hpp"

#include <algorithm>
#include <array>
#include <bit>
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

/// Deflate (RFC 1951) as zlib's run-length strategy codes it, without zlib's search or trees: a run of k
/// equal bytes becomes the byte as a literal and copies of it at distance 1 (up to 258 bytes a copy, the
/// last one or two bytes as literals), all in one block with the fixed Huffman code (RFC 1951, 3.2.6). For
/// pictures of curves, whose rows filtered by "Up" are almost all zeros, that costs a few bits per 258
/// bytes, and finding a run costs a comparison of 8 bytes at a time. The Adler-32 of the bytes is kept
/// along the way, per run rather than per byte.
class RunLengthDeflate {
 public:
  /// Starts a block; `last` marks it the final block of the stream.
  /// `expectedBytes`: room to reserve for the stream.
  RunLengthDeflate(bool last, std::size_t expectedBytes) : last_(last) {
    bytes_.reserve(expectedBytes);
    putBits(last ? 0b011 : 0b010, 3);  // BFINAL, BTYPE 01.
  }

  /// Encodes `size` bytes.
  void put(const std::uint8_t* bytes, std::size_t size) {
    std::size_t i = 0;
    while (i < size) {
      const std::uint8_t value = bytes[i];
      const std::size_t end = runEnd(bytes, i + 1, size, value);
      putRun(value, end - i);
      i = end;
    }
  }

  /// Encodes `count` copies of `value`.
  void putRun(std::uint8_t value, std::size_t count) {
    if (count == 0) return;
    // Adler-32 (RFC 1950) over a run: a += k v; b += k a + v k (k + 1) / 2, modulo 65521 — reduced only
    // every kReduceEvery bytes (and for the result), which 64 bits allow.
    const std::uint64_t k = count;
    b_ += k * a_ + value * (k * (k + 1) / 2);
    a_ += k * value;
    length_ += count;
    sinceReduced_ += count;
    if (sinceReduced_ >= kReduceEvery) reduce();
    putLiteral(value);
    std::size_t left = count - 1;
    while (left >= 3) {
      const std::size_t copy = std::min<std::size_t>(left, 258);
      const Code& c = lengthCodes()[copy];
      putBits(c.bits, c.length);  // Followed by distance code 0 (distance 1): five zero bits.
      left -= copy;
    }
    for (; left > 0; --left) putLiteral(value);
  }

  /// Ends the block and returns the stream. A final block is padded to a whole byte; any other is followed
  /// by an empty stored block, which aligns it the same way (zlib's Z_SYNC_FLUSH), so that the next part
  /// can follow.
  std::string finish() && {
    putBits(0, 7);              // End of block, code 256.
    if (!last_) putBits(0, 3);  // An empty stored block: BFINAL 0, BTYPE 00, LEN 0, NLEN 0xffff.
    putBits(0, (8 - bits_ % 8) % 8);
    while (bits_ > 0) {
      bytes_.push_back(static_cast<char>(accumulator_ & 0xff));
      accumulator_ >>= 8;
      bits_ -= 8;
    }
    if (!last_) bytes_.append("\x00\x00\xff\xff", 4);
    return std::move(bytes_);
  }

  std::uint32_t adler() {
    reduce();
    return static_cast<std::uint32_t>((b_ << 16) | a_);
  }
  std::uint64_t length() const { return length_; }

 private:
  static constexpr std::uint64_t kAdlerModulus = 65521;
  /// Unreduced, after n bytes a < 65521 + 255 n and b < 65521 (1 + n) + 255 n (n + 1) / 2 + k a for a run of
  /// k < 2^16 (each put() or putRun() call passes at most a row, under 2^16 bytes): below 2^63 for n < 2^24.
  static constexpr std::uint64_t kReduceEvery = std::uint64_t{1} << 22;

  void reduce() {
    a_ %= kAdlerModulus;
    b_ %= kAdlerModulus;
    sinceReduced_ = 0;
  }

  /// A Huffman code with any extra bits after it, as they go into the stream (least significant bit first).
  struct Code {
    std::uint32_t bits = 0;
    int length = 0;
  };

  /// The fixed code's codes are sent most significant bit first.
  static constexpr std::uint32_t reversed(std::uint32_t code, int length) {
    std::uint32_t r = 0;
    for (int i = 0; i < length; ++i) r |= ((code >> i) & 1u) << (length - 1 - i);
    return r;
  }

  static const std::array<Code, 256>& literalCodes() {
    static const std::array<Code, 256> codes = [] {
      std::array<Code, 256> c{};
      for (std::uint32_t v = 0; v < 256; ++v)
        c[v] = v < 144 ? Code{reversed(0x30 + v, 8), 8} : Code{reversed(0x190 + v - 144, 9), 9};
      return c;
    }();
    return codes;
  }

  /// For each length 3...258: its length code (257...285, 7 or 8 bits), its extra bits, and room for the
  /// five bits of distance code 0, which are zeros.
  static const std::array<Code, 259>& lengthCodes() {
    static const std::array<Code, 259> codes = [] {
      constexpr int kBase[29] = {3,  4,  5,  6,  7,  8,  9,  10, 11,  13,  15,  17,  19,  23, 27,
                                 31, 35, 43, 51, 59, 67, 83, 99, 115, 131, 163, 195, 227, 258};
      constexpr int kExtra[29] = {0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2,
                                  2, 3, 3, 3, 3, 4, 4, 4, 4, 5, 5, 5, 5, 0};
      std::array<Code, 259> c{};
      for (int i = 0; i < 29; ++i) {
        const std::uint32_t symbol = 257 + static_cast<std::uint32_t>(i);
        const Code huffman =
            symbol < 280 ? Code{reversed(symbol - 256, 7), 7} : Code{reversed(0xc0 + symbol - 280, 8), 8};
        const int end = i + 1 < 29 ? kBase[i + 1] : 259;
        for (int length = kBase[i]; length < end; ++length) {
          const auto extra = static_cast<std::uint32_t>(length - kBase[i]);
          c[static_cast<std::size_t>(length)] = {huffman.bits | (extra << huffman.length),
                                                 huffman.length + kExtra[i] + 5};
        }
      }
      return c;
    }();
    return codes;
  }

  /// The end of the run of `value` that continues at `from` (the first index in [from, size) whose byte
  /// differs, or size).
  static std::size_t runEnd(const std::uint8_t* bytes, std::size_t from, std::size_t size, std::uint8_t value) {
    std::size_t i = from;
    if constexpr (std::endian::native == std::endian::little) {
      const std::uint64_t pattern = 0x0101010101010101ull * value;
      for (; i + 8 <= size; i += 8) {
        std::uint64_t word;
        std::memcpy(&word, bytes + i, 8);
        if (const std::uint64_t differ = word ^ pattern; differ != 0)
          return i + static_cast<std::size_t>(std::countr_zero(differ) / 8);
      }
    }
    while (i < size && bytes[i] == value) ++i;
    return i;
  }

  void putLiteral(std::uint8_t value) {
    const Code& c = literalCodes()[value];
    putBits(c.bits, c.length);
  }

  void putBits(std::uint32_t bits, int count) {
    accumulator_ |= std::uint64_t{bits} << bits_;
    bits_ += count;
    if (bits_ >= 32) {
      const char word[4] = {static_cast<char>(accumulator_), static_cast<char>(accumulator_ >> 8),
                            static_cast<char>(accumulator_ >> 16), static_cast<char>(accumulator_ >> 24)};
      bytes_.append(word, 4);
      accumulator_ >>= 32;
      bits_ -= 32;
    }
  }

  bool last_;
  std::string bytes_;
  std::uint64_t accumulator_ = 0;
  int bits_ = 0;
  std::uint64_t a_ = 1, b_ = 0;
  std::uint64_t length_ = 0, sinceReduced_ = 0;
};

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

/// Rows [y0, y1) with filter 2 ("Up": the difference to the row above, the row above y0 included; for the
/// top row the row itself), straight from the picture into the stream: a row equal to the one above — most
/// of a picture of curves — is a run of zeros and is not even subtracted. (RGBA rows that differ in alpha
/// only are subtracted the long way.)
struct DeflatedRows {
  std::string bytes;
  std::uint32_t adler = 1;   ///< Adler-32 of the filtered rows.
  std::uint64_t length = 0;  ///< Bytes of filtered rows.
};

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
  std::string png("\x89PNG\r\n\x1a\n", 8);
  const std::size_t idatBytes = 2 + first.bytes.size() + bottom.bytes.size() + 4;
  png.reserve(8 + 25 + 12 + idatBytes + 12);
  putChunk(png, "IHDR", header);
  // The IDAT chunk is written in place, the streams copied once: a zlib header (deflate, 32 KB window,
  // fastest), the two halves, the Adler-32 of the whole, then the chunk's CRC.
  putBigEndian(png, static_cast<std::uint32_t>(idatBytes));
  const std::size_t typeAt = png.size();
  png += "IDAT\x78\x01";
  png += first.bytes;
  png += bottom.bytes;
  putBigEndian(
      png, static_cast<std::uint32_t>(adler32_combine(first.adler, bottom.adler, static_cast<z_off_t>(bottom.length))));
  const auto* idat = reinterpret_cast<const Bytef*>(png.data() + typeAt);
  putBigEndian(png, static_cast<std::uint32_t>(crc32(0L, idat, static_cast<uInt>(png.size() - typeAt))));
  putChunk(png, "IEND", std::string());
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
