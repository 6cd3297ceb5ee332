// A deflate (RFC 1951) encoder for data made mostly of runs of equal bytes, such as the rows of a picture of
// curves after PNG's "Up" filter: a run of k equal bytes becomes the byte and copies of it at distance 1 (up
// to 258 bytes a copy, the last one or two bytes as literals) — the coding zlib's Z_RLE strategy chooses —
// without zlib's search: finding a run compares 8 bytes at a time. Blocks of about 16,384 codes each get
// their own Huffman codes (RFC 1951 3.2.7), built from the counts of what they hold. The Adler-32 (RFC 1950)
// of the data is kept along the way, per run rather than per byte.
//
// A stream can be made of parts encoded independently (on several threads) and concatenated: every part but
// the last ends byte-aligned after an empty stored block (zlib's Z_SYNC_FLUSH), and their Adler-32s combine
// with zlib's adler32_combine.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace continuum::render {

class RunLengthDeflate {
 public:
  /// `last`: this part ends the stream (its last block is the final one). `expectedBytes`: room to reserve
  /// for the compressed part.
  explicit RunLengthDeflate(bool last, std::size_t expectedBytes = 0);

  /// Encodes `size` bytes.
  void put(const std::uint8_t* bytes, std::size_t size);
  /// Encodes `count` copies of `value`.
  void putRun(std::uint8_t value, std::size_t count);

  /// Ends the part and returns it: raw deflate data, without zlib's header or checksum.
  std::string finish() &&;

  /// The Adler-32 of the bytes encoded so far, and how many there were.
  std::uint32_t adler();
  std::uint64_t length() const { return length_; }

 private:
  void run(std::uint8_t value, std::size_t count);  // Codes and Adler-32 of a run.
  void counted(std::size_t bytes);                  // After each call: length, reduction, block end.
  void flushBlock(bool final);
  void putBits(std::uint32_t bits, int count);
  void reduceAdler();

  bool last_;
  std::string bytes_;
  std::uint64_t accumulator_ = 0;
  int bits_ = 0;
  // Codes of the block being gathered: a literal byte (0-255) or, as 256 + length, a copy of 3-258 bytes.
  std::vector<std::uint16_t> codes_;
  std::uint64_t a_ = 1, b_ = 0;
  std::uint64_t length_ = 0, sinceReduced_ = 0;
};

namespace deflate_detail {
/// Code lengths of a prefix code for `counts` (0: no code), none longer than `limit` (at least log2 of the
/// number of symbols), and complete: at least two symbols get a code. Exposed for its tests.
std::vector<int> limitedLengths(std::vector<std::uint64_t> counts, int limit);
}  // namespace deflate_detail

}  // namespace continuum::render
