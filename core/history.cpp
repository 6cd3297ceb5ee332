#include "core/history.hpp"

#include <algorithm>
#include <bit>
#include <unordered_map>
#include <unordered_set>
#include <utility>

namespace continuum::core {

namespace {

bool sameBits(double a, double b) {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

bool sameBits(const Vec2& a, const Vec2& b) {
  return sameBits(a.x, b.x) && sameBits(a.y, b.y);
}

bool sameBits(const std::optional<Vec2>& a, const std::optional<Vec2>& b) {
  return a.has_value() == b.has_value() && (!a || sameBits(*a, *b));
}

bool sameBits(const std::optional<double>& a, const std::optional<double>& b) {
  return a.has_value() == b.has_value() && (!a || sameBits(*a, *b));
}

// Equal bit for bit. operator== covers every field (including any added later); the doubles are then
// compared by their bits as well, so that -0.0 against 0.0 counts as a change. (A NaN, which no edit
// leaves, makes operator== false: such a change is recorded, never lost.)
bool identical(const Curve& a, const Curve& b) {
  if (!(a == b)) return false;
  if (!sameBits(a.tClose, b.tClose) || !sameBits(a.style.width, b.style.width)) return false;
  if (!sameBits(a.interpolation.startTangent, b.interpolation.startTangent) ||
      !sameBits(a.interpolation.endTangent, b.interpolation.endTangent) || !sameBits(a.comb.scale, b.comb.scale)) {
    return false;
  }
  for (std::size_t i = 0; i < a.knots.size(); ++i) {
    const Knot& p = a.knots[i];
    const Knot& q = b.knots[i];
    if (!sameBits(p.p, q.p) || !sameBits(p.in, q.in) || !sameBits(p.out, q.out) || !sameBits(p.t, q.t)) return false;
  }
  return true;
}

std::vector<std::int64_t> orderOf(const Document& d) {
  std::vector<std::int64_t> order;
  order.reserve(d.curves.size());
  for (const Curve& c : d.curves) order.push_back(c.id);
  return order;
}

const Curve* find(const Document& d, std::int64_t id) {
  for (const Curve& c : d.curves) {
    if (c.id == id) return &c;
  }
  return nullptr;
}

std::size_t curveBytes(const Curve& c) {
  return sizeof(Curve) + c.knots.size() * sizeof(Knot) + c.style.color.size();
}

}  // namespace

History::History(std::size_t maxEntries, std::size_t maxBytes) : maxEntries_(maxEntries), maxBytes_(maxBytes) {}

bool History::record(std::string label, const Document& before, const Document& after,
                     std::span<const std::int64_t> touched) {
  Entry e;
  e.orderBefore = orderOf(before);
  e.orderAfter = orderOf(after);

  // The stored ids: those touched, then any curve on one side only (added or removed), each once.
  std::vector<std::int64_t> ids;
  std::unordered_set<std::int64_t> seen;
  auto add = [&](std::int64_t id) {
    if (seen.insert(id).second) ids.push_back(id);
  };
  for (std::int64_t id : touched) add(id);
  const std::unordered_set<std::int64_t> inBefore(e.orderBefore.begin(), e.orderBefore.end());
  const std::unordered_set<std::int64_t> inAfter(e.orderAfter.begin(), e.orderAfter.end());
  for (std::int64_t id : e.orderBefore) {
    if (!inAfter.contains(id)) add(id);
  }
  for (std::int64_t id : e.orderAfter) {
    if (!inBefore.contains(id)) add(id);
  }

  bool changed = e.orderBefore != e.orderAfter;
  for (std::int64_t id : ids) {
    const Curve* b = find(before, id);
    const Curve* a = find(after, id);
    if (b && a && identical(*b, *a)) continue;  // unchanged: neither side needs it
    if (!b && !a) continue;                     // a touched id on neither side
    changed = true;
    if (b) e.before.push_back(*b);
    if (a) e.after.push_back(*a);
  }
  if (!changed) return false;

  e.label = std::move(label);
  e.bytes = sizeof(Entry) + e.label.size() + (e.orderBefore.size() + e.orderAfter.size()) * sizeof(std::int64_t);
  for (const Curve& c : e.before) e.bytes += curveBytes(c);
  for (const Curve& c : e.after) e.bytes += curveBytes(c);

  // The redo entries go; if the saved state was among them it can never come back.
  while (entries_.size() > position_) {
    bytes_ -= entries_.back().bytes;
    entries_.pop_back();
  }
  if (saved_ && *saved_ > done()) saved_.reset();

  bytes_ += e.bytes;
  entries_.push_back(std::move(e));
  ++position_;
  trim();
  return true;
}

void History::trim() {
  // Called after a record, when every entry is done: the front ones are the oldest done.
  while (!entries_.empty() && position_ > 0 && (entries_.size() > maxEntries_ || bytes_ > maxBytes_)) {
    bytes_ -= entries_.front().bytes;
    entries_.pop_front();
    --position_;
    ++dropped_;
  }
  // The oldest state still reachable is the one before the first entry kept (done() == dropped_ there).
  if (saved_ && *saved_ < dropped_) saved_.reset();
}

bool History::canUndo() const {
  return position_ > 0;
}
bool History::canRedo() const {
  return position_ < entries_.size();
}

std::string History::undoLabel() const {
  return canUndo() ? entries_[position_ - 1].label : std::string();
}
std::string History::redoLabel() const {
  return canRedo() ? entries_[position_].label : std::string();
}

bool History::apply(Document& d, const std::vector<std::int64_t>& order, const std::vector<Curve>& curves) {
  std::unordered_map<std::int64_t, const Curve*> stored, current;
  for (const Curve& c : curves) stored.emplace(c.id, &c);
  for (const Curve& c : d.curves) current.emplace(c.id, &c);
  std::vector<Curve> result;
  result.reserve(order.size());
  for (std::int64_t id : order) {
    if (auto it = stored.find(id); it != stored.end()) {
      result.push_back(*it->second);
    } else if (auto jt = current.find(id); jt != current.end()) {
      result.push_back(*jt->second);
    } else {
      return false;
    }
  }
  d.curves = std::move(result);  // d.view stays: panning is not part of history
  return true;
}

bool History::undo(Document& d) {
  if (!canUndo()) return false;
  const Entry& e = entries_[position_ - 1];
  if (!apply(d, e.orderBefore, e.before)) return false;
  --position_;
  return true;
}

bool History::redo(Document& d) {
  if (!canRedo()) return false;
  const Entry& e = entries_[position_];
  if (!apply(d, e.orderAfter, e.after)) return false;
  ++position_;
  return true;
}

void History::markSaved() {
  saved_ = done();
}

bool History::dirty() const {
  return !saved_ || *saved_ != done();
}

void History::clear() {
  const bool wasDirty = dirty();
  entries_.clear();
  position_ = 0;
  bytes_ = 0;
  dropped_ = 0;
  saved_ = wasDirty ? std::nullopt : std::optional<std::ptrdiff_t>(0);
}

std::vector<std::string> History::labels() const {
  std::vector<std::string> out;
  out.reserve(entries_.size());
  for (const Entry& e : entries_) out.push_back(e.label);
  return out;
}

}  // namespace continuum::core
