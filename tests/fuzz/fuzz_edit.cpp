// libFuzzer target: editing operations (core/edit.hpp) on hostile geometry. The input bytes build a small
// document (two curves, any modes, coordinates and parameters spread over many magnitudes) and then a
// sequence of operations with their arguments. Invariants: no crash and no exception; a refused operation
// leaves the document equal to before and says why in one short line; an accepted one leaves a document
// that validates (what a save writes) with every number finite and within ±1e15.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>

#include "core/edit.hpp"
#include "core/io/document_io.hpp"
#include "tests/fuzz/fuzz_check.hpp"

namespace {

using namespace continuum;

/// Reads the fuzzer's bytes as a stream of small numbers; zeros once they run out.
class Bytes {
 public:
  Bytes(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
  std::uint8_t byte() { return at_ < size_ ? data_[at_++] : 0; }
  bool done() const { return at_ >= size_; }
  int pick(int n) { return byte() % n; }
  /// A coordinate from -1e6 to 1e6, with magnitudes from 1e-9 up, or exactly 0.
  double coordinate() {
    const int b = byte();
    if (b == 0) return 0.0;
    const double mantissa = (byte() - 128) / 16.0;
    return mantissa * std::pow(10.0, (b % 16) - 9);
  }

 private:
  const std::uint8_t* data_;
  std::size_t size_, at_ = 0;
};

core::Document documentFrom(Bytes& in) {
  core::Document d;
  std::int64_t id = 1;
  for (int c = 0; c < 2; ++c) {
    core::Curve curve;
    curve.id = id++;
    const int n = 2 + in.pick(5);
    double t = in.coordinate();
    for (int i = 0; i < n; ++i) {
      core::Knot k;
      k.id = id++;
      k.p = {in.coordinate(), in.coordinate()};
      k.in = k.p + core::Vec2{in.coordinate(), in.coordinate()};
      k.out = k.p + core::Vec2{in.coordinate(), in.coordinate()};
      t += std::abs(in.coordinate()) + 1e-6;
      k.t = t;
      k.mode = static_cast<core::KnotMode>(in.pick(5));
      curve.knots.push_back(k);
    }
    curve.closed = n >= 3 && in.pick(2) == 1;
    curve.tClose = t + 1.0;
    d.curves.push_back(curve);
  }
  return d;
}

std::int64_t someKnot(const core::Document& d, Bytes& in) {
  const core::Curve& c = d.curves[in.pick(static_cast<int>(d.curves.size()))];
  return c.knots[in.pick(static_cast<int>(c.knots.size()))].id;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  Bytes in(data, size);
  return fuzz::run([&] {
    core::Document d = documentFrom(in);
    if (!core::validateDocument(d).ok()) return;  // Not a document a user could have.
    for (int step = 0; step < 16 && !in.done() && !d.curves.empty(); ++step) {
      const core::Document before = d;
      const std::int64_t knot = someKnot(d, in);
      const std::int64_t curve = d.curves[in.pick(static_cast<int>(d.curves.size()))].id;
      core::Result<core::EditReport> r = core::Error{"none"};
      switch (in.pick(9)) {
        case 0: {
          const core::PointMove m{knot, static_cast<core::KnotPart>(in.pick(3)), {in.coordinate(), in.coordinate()}};
          r = core::movePoints(d, std::span<const core::PointMove>(&m, 1));
          break;
        }
        case 1:
          r = core::setMode(d, std::span<const std::int64_t>(&knot, 1), static_cast<core::KnotMode>(in.pick(5)));
          break;
        case 2:
          r = core::insertKnot(d, curve, in.pick(6), (in.byte() + 1) / 258.0);
          break;
        case 3:
          r = core::deleteKnots(d, std::span<const std::int64_t>(&knot, 1));
          break;
        case 4:
          r = core::breakAt(d, knot);
          break;
        case 5:
          r = core::join(d, knot, someKnot(d, in));
          break;
        case 6:
          r = core::setClosed(d, curve, in.pick(2) == 1);
          break;
        case 7:
          r = core::setInterval(d, knot, std::abs(in.coordinate()));
          break;
        default:
          r = core::setKind(d, curve, static_cast<core::CurveKind>(in.pick(2)));
          break;
      }
      if (!r.ok()) {
        fuzz::requireMessage(r.error().message);
        fuzz::require(d == before, "a refused operation changed the document", r.error().message);
        continue;
      }
      const core::Status valid = core::validateDocument(d);
      fuzz::require(valid.ok(), "an operation left a document a save would refuse",
                    valid.ok() ? "" : valid.error().message);
      fuzz::require(core::allFinite(d), "an operation left a number that is not finite or beyond 1e15");
    }
  });
}
