// Random sequences of editing operations (core/edit.hpp) with undo and redo (core/history.hpp) interleaved:
// the document they end in equals, bit for bit, the document that replaying only the surviving operations
// (those not undone, or redone) on the starting document gives. Every intermediate document is valid and
// finite. Seeded, so a failure names its seed and step.
#include <gtest/gtest.h>

#include <cstring>
#include <random>
#include <variant>

#include "core/edit.hpp"
#include "core/history.hpp"
#include "core/io/document_io.hpp"

namespace continuum::core {
namespace {

struct Move {
  std::int64_t knot;
  KnotPart part;
  Vec2 to;
};
struct SetModeOp {
  std::int64_t knot;
  KnotMode mode;
};
struct Insert {
  std::int64_t curve;
  int segment;
  double u;
};
struct Delete {
  std::int64_t knot;
};
struct Break {
  std::int64_t knot;
};
struct Join {
  std::int64_t a, b;
};
struct Close {
  std::int64_t curve;
  bool closed;
};
using Op = std::variant<Move, SetModeOp, Insert, Delete, Break, Join, Close>;

Result<EditReport> run(Document& d, const Op& op) {
  return std::visit(
      [&](const auto& o) -> Result<EditReport> {
        using T = std::decay_t<decltype(o)>;
        if constexpr (std::is_same_v<T, Move>) {
          const PointMove m{o.knot, o.part, o.to};
          return movePoints(d, std::span<const PointMove>(&m, 1));
        } else if constexpr (std::is_same_v<T, SetModeOp>) {
          return setMode(d, std::span<const std::int64_t>(&o.knot, 1), o.mode);
        } else if constexpr (std::is_same_v<T, Insert>) {
          return insertKnot(d, o.curve, o.segment, o.u);
        } else if constexpr (std::is_same_v<T, Delete>) {
          return deleteKnots(d, std::span<const std::int64_t>(&o.knot, 1));
        } else if constexpr (std::is_same_v<T, Break>) {
          return breakAt(d, o.knot);
        } else if constexpr (std::is_same_v<T, Join>) {
          return join(d, o.a, o.b);
        } else {
          return setClosed(d, o.curve, o.closed);
        }
      },
      op);
}

bool sameBits(const Document& a, const Document& b) {
  if (!(a == b)) return false;
  for (std::size_t i = 0; i < a.curves.size(); ++i) {
    const Curve &x = a.curves[i], &y = b.curves[i];
    if (std::memcmp(&x.tClose, &y.tClose, sizeof(double)) != 0) return false;
    for (std::size_t j = 0; j < x.knots.size(); ++j) {
      const Knot &p = x.knots[j], &q = y.knots[j];
      const double u[] = {p.p.x, p.p.y, p.in.x, p.in.y, p.out.x, p.out.y, p.t};
      const double v[] = {q.p.x, q.p.y, q.in.x, q.in.y, q.out.x, q.out.y, q.t};
      if (std::memcmp(u, v, sizeof u) != 0) return false;
    }
  }
  return true;
}

/// Two open handles curves of 6 knots with random modes, handles along the chord directions.
Document start(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> jitter(-0.3, 0.3);
  std::uniform_int_distribution<int> mode(0, 4);
  Document d;
  std::int64_t id = 1;
  for (int c = 0; c < 2; ++c) {
    Curve curve;
    curve.id = id++;
    for (int i = 0; i < 6; ++i) {
      Knot k;
      k.id = id++;
      k.p = {i + jitter(rng), 2.0 * c + jitter(rng)};
      k.in = k.p - Vec2{0.3, jitter(rng) * 0.2};
      k.out = k.p + Vec2{0.3, jitter(rng) * 0.2};
      k.t = i;
      k.mode = static_cast<KnotMode>(mode(rng));
      curve.knots.push_back(k);
    }
    d.curves.push_back(curve);
  }
  // Make the modes hold before the sequence starts.
  for (Curve& c : d.curves) EXPECT_TRUE(enforce(c, {}).ok());
  return d;
}

Op randomOp(const Document& d, std::mt19937_64& rng) {
  auto pick = [&](int n) { return std::uniform_int_distribution<int>(0, n - 1)(rng); };
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const Curve& c = d.curves[pick(static_cast<int>(d.curves.size()))];
  const Knot& k = c.knots[pick(static_cast<int>(c.knots.size()))];
  switch (pick(10)) {
    case 0:
      return SetModeOp{k.id, static_cast<KnotMode>(pick(5))};
    case 1:
      return Insert{c.id, pick(static_cast<int>(c.knots.size()) - (c.closed ? 0 : 1)), 0.1 + 0.8 * unit(rng)};
    case 2:
      return Delete{k.id};
    case 3:
      return Break{k.id};
    case 4: {
      const Curve& other = d.curves[pick(static_cast<int>(d.curves.size()))];
      return Join{pick(2) ? c.knots.front().id : c.knots.back().id,
                  pick(2) ? other.knots.front().id : other.knots.back().id};
    }
    case 5:
      return Close{c.id, !c.closed};
    default: {
      const KnotPart part = static_cast<KnotPart>(pick(3));
      const Vec2 from = part == KnotPart::Point ? k.p : part == KnotPart::In ? k.in : k.out;
      return Move{k.id, part, from + Vec2{unit(rng) - 0.5, unit(rng) - 0.5}};
    }
  }
}

TEST(EditSequences, UndoAndRedoEndWhereReplayingTheSurvivingOperationsEnds) {
  constexpr int kSeeds = 40, kSteps = 50;
  int applied = 0, undone = 0, redone = 0, refused = 0;
  for (int seed = 1; seed <= kSeeds; ++seed) {
    std::mt19937_64 rng(seed);
    const Document initial = start(rng);
    Document d = initial;
    History history;
    std::vector<Op> done, redoable;
    for (int step = 0; step < kSteps; ++step) {
      SCOPED_TRACE("seed " + std::to_string(seed) + ", step " + std::to_string(step));
      const double dice = std::uniform_real_distribution<double>(0.0, 1.0)(rng);
      if (dice < 0.15 && history.canUndo()) {
        ASSERT_TRUE(history.undo(d));
        redoable.push_back(done.back());
        done.pop_back();
        ++undone;
      } else if (dice < 0.25 && history.canRedo()) {
        ASSERT_TRUE(history.redo(d));
        done.push_back(redoable.back());
        redoable.pop_back();
        ++redone;
      } else if (!d.curves.empty()) {
        const Op op = randomOp(d, rng);
        const Document before = d;
        auto r = run(d, op);
        if (!r) {
          EXPECT_TRUE(sameBits(d, before)) << "a refused operation changed the document: " << r.error().message;
          ++refused;
          continue;
        }
        if (history.record("op", before, d, r->curvesTouched)) {
          done.push_back(op);
          redoable.clear();
          ++applied;
        }
      }
      ASSERT_TRUE(validateDocument(d).ok()) << validateDocument(d).error().message;
      ASSERT_TRUE(allFinite(d));
    }
    Document replayed = initial;
    for (const Op& op : done) ASSERT_TRUE(run(replayed, op).ok()) << "seed " << seed;
    EXPECT_TRUE(sameBits(replayed, d)) << "seed " << seed;
  }
  // The sequences exercised every path (figures vary with the implementation; they must not be zero).
  EXPECT_GT(applied, kSeeds * 10);
  EXPECT_GT(undone, kSeeds);
  EXPECT_GT(redone, kSeeds / 2);
  EXPECT_GT(refused, 0);
  std::printf("applied %d, undone %d, redone %d, refused %d\n", applied, undone, redone, refused);
}

}  // namespace
}  // namespace continuum::core
