#include "render/deflate.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cstring>
#include <utility>

namespace continuum::render {

namespace {

constexpr std::uint64_t kAdlerModulus = 65521;
/// Unreduced, after n bytes a < 65521 + 255 n and b < 65521 (1 + n) + 255 n (n + 1) / 2: below 2^63 for
/// n < 2^24. The sums are checked after every piece of at most kLargestCall bytes.
constexpr std::uint64_t kReduceEvery = std::uint64_t{1} << 22;
constexpr std::size_t kLargestCall = std::size_t{1} << 16;
/// Codes per block (a block ends before the first run beyond): enough for the Huffman codes to pay for
/// their description, few enough to follow changes in the data, as zlib's blocks do.
constexpr std::size_t kBlockCodes = std::size_t{1} << 14;
constexpr int kMaxCodeLength = 15;       // Literal/length and distance codes (RFC 1951 3.2.7).
constexpr int kMaxCodeLengthLength = 7;  // The code of the code lengths.
constexpr std::size_t kLiteralLengthSymbols = 286;
constexpr std::uint32_t kEndOfBlock = 256;
/// The order in which the code lengths of the code-length code are sent.
constexpr int kCodeLengthOrder[19] = {16, 17, 18, 0, 8, 7, 9, 6, 10, 5, 11, 4, 12, 3, 13, 2, 14, 1, 15};

/// A copy's length 3-258 as the stream has it: a symbol 257-285 and extra bits after its code.
struct LengthSymbol {
  std::uint16_t symbol = 0;
  std::uint8_t extraBits = 0;
  std::uint16_t extra = 0;
};

const std::array<LengthSymbol, 259>& lengthSymbols() {
  static const std::array<LengthSymbol, 259> table = [] {
    constexpr int kBase[29] = {3,  4,  5,  6,  7,  8,  9,  10, 11,  13,  15,  17,  19,  23, 27,
                               31, 35, 43, 51, 59, 67, 83, 99, 115, 131, 163, 195, 227, 258};
    constexpr int kExtra[29] = {0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2, 2, 3, 3, 3, 3, 4, 4, 4, 4, 5, 5, 5, 5, 0};
    std::array<LengthSymbol, 259> t{};
    for (int i = 0; i < 29; ++i) {
      const int end = i + 1 < 29 ? kBase[i + 1] : 259;
      for (int length = kBase[i]; length < end; ++length)
        t[static_cast<std::size_t>(length)] = {static_cast<std::uint16_t>(257 + i),
                                               static_cast<std::uint8_t>(kExtra[i]),
                                               static_cast<std::uint16_t>(length - kBase[i])};
    }
    return t;
  }();
  return table;
}

/// The code lengths of an optimal prefix code for `counts` (0: the symbol gets no code), by Huffman's
/// construction with two queues over the counts in increasing order.
std::vector<int> optimalLengths(const std::vector<std::uint64_t>& counts) {
  std::vector<int> lengths(counts.size(), 0);
  std::vector<std::size_t> leaves;
  for (std::size_t s = 0; s < counts.size(); ++s)
    if (counts[s] > 0) leaves.push_back(s);
  std::stable_sort(leaves.begin(), leaves.end(), [&](std::size_t x, std::size_t y) { return counts[x] < counts[y]; });
  if (leaves.size() == 1) lengths[leaves[0]] = 1;
  if (leaves.size() < 2) return lengths;
  // Nodes 0 .. leaves-1 are the leaves in order, then the merged nodes in the order they are made (their
  // weights never decrease, so the second queue stays sorted by itself).
  const std::size_t leafCount = leaves.size();
  std::vector<std::uint64_t> weight(2 * leafCount - 1);
  std::vector<std::size_t> parent(2 * leafCount - 1, 0);
  for (std::size_t i = 0; i < leafCount; ++i) weight[i] = counts[leaves[i]];
  std::size_t nextLeaf = 0, nextMerged = leafCount, made = leafCount;
  auto takeSmallest = [&] {
    if (nextLeaf < leafCount && (nextMerged == made || weight[nextLeaf] <= weight[nextMerged])) return nextLeaf++;
    return nextMerged++;
  };
  while (made < 2 * leafCount - 1) {
    const std::size_t x = takeSmallest();
    const std::size_t y = takeSmallest();
    weight[made] = weight[x] + weight[y];
    parent[x] = parent[y] = made;
    ++made;
  }
  // Depths from the root (the last node made) down: a parent is always made after its children.
  std::vector<int> depth(2 * leafCount - 1, 0);
  for (std::size_t n = 2 * leafCount - 1; n-- > 0;)
    if (n != 2 * leafCount - 2) depth[n] = depth[parent[n]] + 1;
  for (std::size_t i = 0; i < leafCount; ++i) lengths[leaves[i]] = depth[i];
  return lengths;
}

/// The canonical codes of RFC 1951 3.2.2 for `lengths`, bit-reversed: Huffman codes go into the stream most
/// significant bit first, everything else least significant bit first.
std::vector<std::uint32_t> canonicalCodes(const std::vector<int>& lengths) {
  int countOf[kMaxCodeLength + 1] = {};
  for (const int l : lengths) ++countOf[l];
  countOf[0] = 0;
  std::uint32_t next[kMaxCodeLength + 2] = {};
  std::uint32_t code = 0;
  for (int bits = 1; bits <= kMaxCodeLength; ++bits) {
    code = (code + static_cast<std::uint32_t>(countOf[bits - 1])) << 1;
    next[bits] = code;
  }
  std::vector<std::uint32_t> codes(lengths.size(), 0);
  for (std::size_t s = 0; s < lengths.size(); ++s) {
    const int l = lengths[s];
    if (l == 0) continue;
    const std::uint32_t c = next[l]++;
    std::uint32_t r = 0;
    for (int i = 0; i < l; ++i) r |= ((c >> i) & 1u) << (l - 1 - i);
    codes[s] = r;
  }
  return codes;
}

/// The end of the run of `value` that continues at `from`: the first index in [from, size) whose byte
/// differs, or size.
std::size_t runEnd(const std::uint8_t* bytes, std::size_t from, std::size_t size, std::uint8_t value) {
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

}  // namespace

namespace deflate_detail {

/// Code lengths for `counts`, none longer than `limit`: the counts are halved (rounding up, so that no
/// symbol loses its code) until the optimal code fits, which it does at the latest once they are all 1. At
/// least two symbols get a code, so that the code is complete: inflaters refuse incomplete codes other than
/// a single code of one bit.
std::vector<int> limitedLengths(std::vector<std::uint64_t> counts, int limit) {
  std::size_t used =
      static_cast<std::size_t>(std::count_if(counts.begin(), counts.end(), [](auto c) { return c > 0; }));
  for (std::size_t s = 0; used < 2 && s < counts.size(); ++s) {
    if (counts[s] == 0) {
      counts[s] = 1;
      ++used;
    }
  }
  for (;;) {
    std::vector<int> lengths = optimalLengths(counts);
    if (*std::max_element(lengths.begin(), lengths.end()) <= limit) return lengths;
    for (auto& c : counts) c = (c + 1) / 2;
  }
}

}  // namespace deflate_detail

using deflate_detail::limitedLengths;

RunLengthDeflate::RunLengthDeflate(bool last, std::size_t expectedBytes) : last_(last) {
  bytes_.reserve(expectedBytes);
  codes_.reserve(kBlockCodes + 512);
}

inline void RunLengthDeflate::run(std::uint8_t value, std::size_t count) {
  // Adler-32 over a run of k: a += k v; b += k a + v k (k + 1) / 2.
  const std::uint64_t k = count;
  b_ += k * a_ + value * (k * (k + 1) / 2);
  a_ += k * value;
  codes_.push_back(value);
  std::size_t left = count - 1;
  while (left >= 3) {
    const std::size_t copy = std::min<std::size_t>(left, 258);
    codes_.push_back(static_cast<std::uint16_t>(256 + copy));
    left -= copy;
  }
  for (; left > 0; --left) codes_.push_back(value);
}

void RunLengthDeflate::put(const std::uint8_t* bytes, std::size_t size) {
  for (std::size_t chunk = 0; chunk < size; chunk += kLargestCall) {
    const std::size_t end = std::min(size, chunk + kLargestCall);
    for (std::size_t i = chunk; i < end;) {
      if (codes_.size() >= kBlockCodes) flushBlock(false);
      const std::uint8_t value = bytes[i];
      const std::size_t runEnds = runEnd(bytes, i + 1, end, value);
      if (runEnds - i >= 3) {
        run(value, runEnds - i);
        i = runEnds;
        continue;
      }
      for (; i < runEnds; ++i) {  // Literals, mostly single bytes; the Adler-32 byte by byte.
        a_ += value;
        b_ += a_;
        codes_.push_back(value);
      }
    }
    counted(end - chunk);
  }
}

void RunLengthDeflate::putRun(std::uint8_t value, std::size_t count) {
  for (std::size_t left = count; left > 0;) {
    const std::size_t part = std::min(left, kLargestCall);
    run(value, part);
    counted(part);
    left -= part;
  }
}

void RunLengthDeflate::counted(std::size_t bytes) {
  length_ += bytes;
  sinceReduced_ += bytes;
  if (sinceReduced_ >= kReduceEvery) reduceAdler();  // 64 bits allow reducing modulo 65521 this seldom.
  if (codes_.size() >= kBlockCodes) flushBlock(false);
}

inline void RunLengthDeflate::putBits(std::uint32_t bits, int count) {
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

void RunLengthDeflate::flushBlock(bool final) {
  const auto& lengthTable = lengthSymbols();
  std::vector<std::uint64_t> counts(kLiteralLengthSymbols, 0);
  for (const std::uint16_t c : codes_) ++counts[c < 256 ? c : lengthTable[c - 256u].symbol];
  counts[kEndOfBlock] = 1;
  const std::vector<int> lengths = limitedLengths(counts, kMaxCodeLength);
  const std::vector<std::uint32_t> codes = canonicalCodes(lengths);
  // One distance code, distance 1 (code 0), of one bit: the only distance there is.
  std::size_t literalLengthCount = kLiteralLengthSymbols;
  while (literalLengthCount > 257 && lengths[literalLengthCount - 1] == 0) --literalLengthCount;

  // The code lengths, literal/length then distance, run-length coded with symbols 16 (repeat the previous
  // length 3-6 times), 17 (3-10 zeros) and 18 (11-138 zeros): (symbol, extra bits, extra value).
  std::vector<int> all(lengths.begin(), lengths.begin() + static_cast<std::ptrdiff_t>(literalLengthCount));
  all.push_back(1);
  struct LengthCode {
    int symbol, extraBits, extra;
  };
  std::vector<LengthCode> sequence;
  for (std::size_t i = 0; i < all.size();) {
    const int v = all[i];
    std::size_t run = 1;
    while (i + run < all.size() && all[i + run] == v) ++run;
    i += run;
    if (v == 0) {
      for (; run >= 11; run -= std::min<std::size_t>(run, 138))
        sequence.push_back({18, 7, static_cast<int>(std::min<std::size_t>(run, 138) - 11)});
      if (run >= 3) {
        sequence.push_back({17, 3, static_cast<int>(run - 3)});
        run = 0;
      }
    } else {
      sequence.push_back({v, 0, 0});
      --run;
      for (; run >= 3; run -= std::min<std::size_t>(run, 6))
        sequence.push_back({16, 2, static_cast<int>(std::min<std::size_t>(run, 6) - 3)});
    }
    for (; run > 0; --run) sequence.push_back({v, 0, 0});
  }
  std::vector<std::uint64_t> lengthCounts(19, 0);
  for (const LengthCode& c : sequence) ++lengthCounts[static_cast<std::size_t>(c.symbol)];
  const std::vector<int> lengthLengths = limitedLengths(lengthCounts, kMaxCodeLengthLength);
  const std::vector<std::uint32_t> lengthCodes = canonicalCodes(lengthLengths);
  int sent = 19;
  while (sent > 4 && lengthLengths[static_cast<std::size_t>(kCodeLengthOrder[sent - 1])] == 0) --sent;

  putBits(final ? 1u : 0u, 1);
  putBits(2, 2);  // Dynamic Huffman codes.
  putBits(static_cast<std::uint32_t>(literalLengthCount - 257), 5);
  putBits(0, 5);  // One distance code.
  putBits(static_cast<std::uint32_t>(sent - 4), 4);
  for (int i = 0; i < sent; ++i)
    putBits(static_cast<std::uint32_t>(lengthLengths[static_cast<std::size_t>(kCodeLengthOrder[i])]), 3);
  for (const LengthCode& c : sequence) {
    const auto s = static_cast<std::size_t>(c.symbol);
    putBits(lengthCodes[s], lengthLengths[s]);
    if (c.extraBits > 0) putBits(static_cast<std::uint32_t>(c.extra), c.extraBits);
  }

  for (const std::uint16_t c : codes_) {
    if (c < 256) {
      putBits(codes[c], lengths[c]);
    } else {
      const LengthSymbol& l = lengthTable[c - 256u];
      putBits(codes[l.symbol], lengths[l.symbol]);
      if (l.extraBits > 0) putBits(l.extra, l.extraBits);
      putBits(0, 1);  // Distance code 0: distance 1.
    }
  }
  putBits(codes[kEndOfBlock], lengths[kEndOfBlock]);
  codes_.clear();
}

std::string RunLengthDeflate::finish() && {
  flushBlock(last_);
  if (!last_) putBits(0, 3);  // An empty stored block: BFINAL 0, BTYPE 00, then LEN 0 and NLEN 0xffff.
  putBits(0, (8 - bits_ % 8) % 8);
  while (bits_ > 0) {
    bytes_.push_back(static_cast<char>(accumulator_ & 0xff));
    accumulator_ >>= 8;
    bits_ -= 8;
  }
  if (!last_) bytes_.append("\x00\x00\xff\xff", 4);
  return std::move(bytes_);
}

std::uint32_t RunLengthDeflate::adler() {
  reduceAdler();
  return static_cast<std::uint32_t>((b_ << 16) | a_);
}

void RunLengthDeflate::reduceAdler() {
  a_ %= kAdlerModulus;
  b_ %= kAdlerModulus;
  sinceReduced_ = 0;
}

}  // namespace continuum::render
