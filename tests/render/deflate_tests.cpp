// The run-length deflate encoder (render/deflate.hpp), checked against zlib: whatever it writes, in one part
// or several concatenated, zlib must inflate back to the very bytes (and accept the Adler-32 it kept, which
// must equal zlib's own), for data of every shape — empty, single bytes, runs of every length around the
// 3-byte and 258-byte limits, random bytes of all 256 values over many blocks, skewed counts that force the
// 15-bit code length limit, random shapes, megabytes of zeros, 4 GB for the checksum — and its output must
// stay about as small as zlib's Z_RLE. Its code lengths are checked on their own: complete, within the
// limits, and optimal (against Huffman's rule run here) wherever the optimal code fits.
#include <algorithm>
#include <cstdint>
#include <functional>
#include <queue>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <zlib.h>

#include "render/deflate.hpp"

namespace continuum::render {
namespace {

using Bytes = std::vector<std::uint8_t>;

/// Encodes `data` as `parts` parts split at even positions, fed in calls of at most `call` bytes, and wraps
/// them as one zlib stream: header, the parts, the combined Adler-32. Also checks each part's Adler-32
/// against zlib's.
std::string encode(const Bytes& data, int parts, std::size_t call = 4096) {
  std::string stream("\x78\x01", 2);
  uLong adler = 1;
  for (int p = 0; p < parts; ++p) {
    const std::size_t begin = data.size() * p / parts, end = data.size() * (p + 1) / parts;
    RunLengthDeflate part(p == parts - 1);
    for (std::size_t at = begin; at < end; at += call) part.put(data.data() + at, std::min(call, end - at));
    EXPECT_EQ(part.length(), end - begin);
    EXPECT_EQ(part.adler(), adler32(1, data.data() + begin, static_cast<uInt>(end - begin))) << "part " << p;
    adler = adler32_combine(adler, part.adler(), static_cast<z_off_t>(end - begin));
    stream += std::move(part).finish();
  }
  for (int shift = 24; shift >= 0; shift -= 8) stream.push_back(static_cast<char>(adler >> shift));
  return stream;
}

/// Inflates a zlib stream with zlib, which also checks the Adler-32 at its end.
Bytes inflateAll(const std::string& stream, std::size_t expectedSize) {
  Bytes out(expectedSize + 1);
  z_stream z{};
  EXPECT_EQ(inflateInit(&z), Z_OK);
  z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(stream.data()));
  z.avail_in = static_cast<uInt>(stream.size());
  z.next_out = out.data();
  z.avail_out = static_cast<uInt>(out.size());
  EXPECT_EQ(inflate(&z, Z_FINISH), Z_STREAM_END) << (z.msg ? z.msg : "");
  EXPECT_EQ(z.avail_in, 0u) << "bytes after the end of the stream";
  out.resize(out.size() - z.avail_out);
  inflateEnd(&z);
  return out;
}

/// zlib's own Z_RLE at level 1 on the same bytes: the size to compare with.
std::size_t zlibRleSize(const Bytes& data) {
  z_stream z{};
  deflateInit2(&z, 1, Z_DEFLATED, 15, 8, Z_RLE);
  std::string out(deflateBound(&z, data.size()), '\0');
  z.next_in = const_cast<Bytef*>(data.data());
  z.avail_in = static_cast<uInt>(data.size());
  z.next_out = reinterpret_cast<Bytef*>(out.data());
  z.avail_out = static_cast<uInt>(out.size());
  deflate(&z, Z_FINISH);
  const std::size_t size = out.size() - z.avail_out;
  deflateEnd(&z);
  return size;
}

void expectRoundTrip(const Bytes& data, const char* what) {
  for (const int parts : {1, 2, 3}) {
    for (const std::size_t call : {std::size_t{1}, std::size_t{4801}, std::size_t{65536}}) {
      if (call == 1 && data.size() > 100000) continue;
      const Bytes back = inflateAll(encode(data, parts, call), data.size());
      EXPECT_TRUE(back == data) << what << ": " << parts << " parts, calls of " << call << " bytes";
    }
  }
}

TEST(RunLengthDeflate, NothingAndSingleBytes) {
  expectRoundTrip({}, "empty");
  expectRoundTrip({0}, "one zero");
  expectRoundTrip({255}, "one 255");
  expectRoundTrip({7, 7}, "two equal");
  expectRoundTrip({1, 2, 3}, "three different");
}

TEST(RunLengthDeflate, RunsOfEveryLengthAroundTheCopyLimits) {
  Bytes data;
  for (std::size_t run = 1; run <= 600; ++run) data.insert(data.end(), run, static_cast<std::uint8_t>(run % 3 * 100));
  expectRoundTrip(data, "runs of 1-600");
  for (const std::size_t run : {257, 258, 259, 260, 261, 516, 517, 518, 519}) {
    Bytes one(run, 9);
    one.push_back(10);
    expectRoundTrip(one, "one run near 258 and 516");
  }
}

TEST(RunLengthDeflate, RandomBytesOverManyBlocks) {
  std::mt19937 rng(5);
  Bytes data(300000);
  for (auto& b : data) b = static_cast<std::uint8_t>(rng());
  expectRoundTrip(data, "random bytes");
  const std::size_t size = encode(data, 1).size();
  EXPECT_LT(size, data.size() + data.size() / 50) << "incompressible data grows by at most 2 %";
}

TEST(RunLengthDeflate, SkewedCountsStayWithinFifteenBitCodes) {
  // 19 byte values counted like the Fibonacci numbers 1, 1, 2, ..., 4181 (10,945 bytes, within one block),
  // shuffled: an optimal Huffman code for them is 18 levels deep, and the encoder must limit it to 15.
  std::vector<std::uint8_t> pool;
  std::uint64_t f0 = 1, f1 = 1;
  for (int symbol = 0; symbol < 19; ++symbol) {
    pool.insert(pool.end(), f0, static_cast<std::uint8_t>(symbol * 13));
    const std::uint64_t next = f0 + f1;
    f0 = f1;
    f1 = next;
  }
  ASSERT_EQ(pool.size(), 10945u);
  std::mt19937 rng(3);
  Bytes data;
  for (int copy = 0; copy < 4; ++copy) {
    std::shuffle(pool.begin(), pool.end(), rng);
    data.insert(data.end(), pool.begin(), pool.end());
  }
  expectRoundTrip(data, "Fibonacci counts");
}

/// The cost sum(count * length) of an optimal prefix code, by Huffman's rule with a priority queue: the sum
/// of the weights of all merged nodes.
std::uint64_t optimalCost(const std::vector<std::uint64_t>& counts) {
  std::priority_queue<std::uint64_t, std::vector<std::uint64_t>, std::greater<>> queue;
  for (const auto c : counts)
    if (c > 0) queue.push(c);
  std::uint64_t cost = 0;
  while (queue.size() > 1) {
    const std::uint64_t a = queue.top();
    queue.pop();
    const std::uint64_t b = queue.top();
    queue.pop();
    cost += a + b;
    queue.push(a + b);
  }
  return cost;
}

TEST(RunLengthDeflate, CodeLengthsAreCompleteWithinTheLimitAndOptimalWhenThatFits) {
  std::mt19937_64 rng(17);
  int limited = 0, optimal = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const bool lengthCode = trial % 3 == 0;  // The 19-symbol code of the code lengths, limit 7.
    const std::size_t symbols = lengthCode ? 19 : 2 + rng() % 285;
    const int limit = lengthCode ? 7 : 15;
    std::vector<std::uint64_t> counts(symbols, 0);
    const int shape = trial % 4;
    std::uint64_t f0 = 1, f1 = 1;
    for (auto& c : counts) {
      if (rng() % 3 == 0) continue;  // Unused.
      if (shape == 0) {
        c = 1 + rng() % 100;
      } else if (shape == 1) {
        c = std::uint64_t{1} << (rng() % 40);  // Very skewed.
      } else if (shape == 2) {
        c = f0;  // Fibonacci: the deepest optimal codes.
        const std::uint64_t next = f0 + f1;
        f0 = f1;
        f1 = next;
      } else {
        c = rng() % 3 == 0 ? 1 + rng() % 1000000 : 1;
      }
    }
    const std::vector<int> lengths = deflate_detail::limitedLengths(counts, limit);
    ASSERT_EQ(lengths.size(), symbols);
    // Kraft: a complete code has sum 2^-length = 1, here in units of 2^-limit.
    std::uint64_t kraft = 0, cost = 0;
    int coded = 0, longest = 0;
    for (std::size_t i = 0; i < symbols; ++i) {
      if (counts[i] > 0) {
        ASSERT_GT(lengths[i], 0) << "a used symbol has no code, trial " << trial;
      }
      ASSERT_LE(lengths[i], limit) << "trial " << trial;
      if (lengths[i] == 0) continue;
      ++coded;
      longest = std::max(longest, lengths[i]);
      kraft += std::uint64_t{1} << (limit - lengths[i]);
      cost += counts[i] * static_cast<std::uint64_t>(lengths[i]);
    }
    ASSERT_GE(coded, 2) << "trial " << trial;
    ASSERT_EQ(kraft, std::uint64_t{1} << limit) << "incomplete or over-full code, trial " << trial;
    // Where the counts' optimal code fits within the limit, it is the one given (no halving happened).
    const std::vector<int> unlimited = deflate_detail::limitedLengths(counts, 64);
    const int deepest = *std::max_element(unlimited.begin(), unlimited.end());
    if (deepest <= limit && std::count_if(counts.begin(), counts.end(), [](auto c) { return c > 0; }) >= 2) {
      EXPECT_EQ(cost, optimalCost(counts)) << "trial " << trial;
      ++optimal;
    }
    limited += deepest > limit;
  }
  EXPECT_GT(limited, 300) << "trials that needed the limit";
  EXPECT_GT(optimal, 300) << "trials checked for optimality";
}

TEST(RunLengthDeflate, RandomShapesRoundTrip) {
  // Runs of random lengths over a few values, Zipf-like and uniform bytes, picture rows: random calls of
  // put() and putRun(), in 1-4 parts.
  std::mt19937 rng(23);
  for (int trial = 0; trial < 120; ++trial) {
    const int shape = trial % 4;
    const std::size_t size = rng() % (trial % 10 == 0 ? 2000000 : 60000);
    Bytes data;
    data.reserve(size);
    while (data.size() < size) {
      const std::uint8_t value = shape == 0   ? static_cast<std::uint8_t>(rng() % 3)
                                 : shape == 1 ? static_cast<std::uint8_t>(rng() % (1 + rng() % 256))
                                 : shape == 2 ? static_cast<std::uint8_t>(rng())
                                              : static_cast<std::uint8_t>(rng() % 8 == 0 ? rng() % 40 : 0);
      const std::size_t run = shape == 2 ? 1 : 1 + rng() % (rng() % 4 == 0 ? 2000 : 6);
      data.insert(data.end(), std::min(run, size - data.size()), value);
    }
    const int parts = 1 + trial % 4;
    std::string stream("\x78\x01", 2);
    uLong adler = 1;
    for (int p = 0; p < parts; ++p) {
      const std::size_t begin = data.size() * p / parts, end = data.size() * (p + 1) / parts;
      RunLengthDeflate part(p == parts - 1);
      for (std::size_t at = begin; at < end;) {
        const std::size_t n = std::min<std::size_t>(end - at, 1 + rng() % 9000);
        if (rng() % 4 == 0 && std::count(data.begin() + static_cast<std::ptrdiff_t>(at),
                                         data.begin() + static_cast<std::ptrdiff_t>(at + n),
                                         data[at]) == static_cast<std::ptrdiff_t>(n)) {
          part.putRun(data[at], n);
        } else {
          part.put(data.data() + at, n);
        }
        at += n;
      }
      ASSERT_EQ(part.adler(), adler32(1, data.data() + begin, static_cast<uInt>(end - begin))) << "trial " << trial;
      adler = adler32_combine(adler, part.adler(), static_cast<z_off_t>(end - begin));
      stream += std::move(part).finish();
    }
    for (int shift = 24; shift >= 0; shift -= 8) stream.push_back(static_cast<char>(adler >> shift));
    ASSERT_TRUE(inflateAll(stream, data.size()) == data) << "trial " << trial << ", " << data.size() << " bytes";
  }
}

TEST(RunLengthDeflate, MegabytesOfZerosAndTheirChecksum) {
  // 20 MB: the Adler-32 sums are reduced several times along the way.
  Bytes data(20u << 20, 0);
  data[12345] = 1;
  data[data.size() - 1] = 200;
  expectRoundTrip(data, "zeros");
  EXPECT_LT(encode(data, 2).size(), data.size() / 500);
  // All of it in one call, and runs of 255 of 10 MB and more passed to putRun at once.
  EXPECT_TRUE(inflateAll(encode(data, 1, data.size()), data.size()) == data) << "one call";
  RunLengthDeflate runs(true);
  runs.putRun(255, 10u << 20);
  runs.putRun(3, 1);
  runs.putRun(255, (12u << 20) + 7);
  Bytes expected(10u << 20, 255);
  expected.push_back(3);
  expected.insert(expected.end(), (12u << 20) + 7, 255);
  EXPECT_EQ(runs.length(), expected.size());
  EXPECT_EQ(runs.adler(), adler32(1, expected.data(), static_cast<uInt>(expected.size())));
  const std::uint32_t adler = runs.adler();
  std::string stream = std::string("\x78\x01", 2) + std::move(runs).finish();
  for (int shift = 24; shift >= 0; shift -= 8) stream.push_back(static_cast<char>(adler >> shift));
  EXPECT_TRUE(inflateAll(stream, expected.size()) == expected) << "long runs";
}

TEST(RunLengthDeflate, TheChecksumOfFourGigabytesIsZlibs) {
  // Adler-32's sums, kept unreduced between reductions, would overflow 64 bits after ~2^28 bytes of 255
  // if the reductions did not come as often as they must.
  const std::size_t block = std::size_t{1} << 20;
  const Bytes ones(block, 255);
  const uLong blockAdler = adler32(1, ones.data(), static_cast<uInt>(block));
  uLong expected = 1;
  RunLengthDeflate run(true);
  for (int i = 0; i < 4096; ++i) {
    expected = adler32_combine(expected, blockAdler, static_cast<z_off_t>(block));
    if (i % 2 == 0) {
      run.putRun(255, block);
    } else {
      run.put(ones.data(), block);
    }
  }
  EXPECT_EQ(run.length(), std::uint64_t{4096} * block);
  EXPECT_EQ(run.adler(), expected);
}

TEST(RunLengthDeflate, PictureRowsAreAboutAsSmallAsZlibMakesThem) {
  // Rows of a picture of thin curves after the Up filter: filter byte 2, zeros, a few short bursts where an
  // anti-aliased curve crosses the row.
  std::mt19937 rng(11);
  Bytes data;
  const std::size_t row = 1600 * 3;
  for (int y = 0; y < 1000; ++y) {
    Bytes r(row + 1, 0);
    r[0] = 2;
    const int bursts = static_cast<int>(rng() % 6);
    for (int b = 0; b < bursts; ++b) {
      const std::size_t at = 1 + rng() % (row - 12);
      for (std::size_t i = 0; i < 9; ++i) r[at + i] = static_cast<std::uint8_t>(rng() % 40 + 220);
    }
    data.insert(data.end(), r.begin(), r.end());
  }
  expectRoundTrip(data, "picture rows");
  // Fed a row a call, as the PNG writer does (a run never continues into the next call), in two parts.
  const std::size_t ours = encode(data, 2, row + 1).size(), zlib = zlibRleSize(data);
  EXPECT_LT(ours, zlib + zlib / 100) << "ours " << ours << " bytes, zlib's Z_RLE " << zlib;
}

}  // namespace
}  // namespace continuum::render
