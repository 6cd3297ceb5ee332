// Undo and redo of document edits. One entry per finished gesture or inspector edit, with a label a user
// reads in the menu ("Move knot 7", "Set mode G² on 3 knots"). An entry stores only the curves the change
// touched, before and after, and the order of the curves, so that undo and redo restore the document bit
// for bit. Bounded by a count and by the memory its entries hold (the oldest entries go first). Knows which
// entry matches the saved file, so that undoing back to it makes the document clean again.
// Must never include GL, GLFW, glad or ImGui headers.
#pragma once

#include <cstddef>
#include <cstdint>
#include <deque>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/document.hpp"

namespace continuum::core {

class History {
 public:
  static constexpr std::size_t kDefaultMaxEntries = 1000;
  static constexpr std::size_t kDefaultMaxBytes = std::size_t{512} << 20;

  explicit History(std::size_t maxEntries = kDefaultMaxEntries, std::size_t maxBytes = kDefaultMaxBytes);

  /// Records a change from `before` to `after` (the whole documents; only the curves whose ids are in
  /// `touched`, plus any curve added or removed, are stored — the caller promises the others are equal).
  /// Clears the redo entries. An empty change (after == before on the touched curves and the same curve
  /// order) records nothing and returns false.
  bool record(std::string label, const Document& before, const Document& after, std::span<const std::int64_t> touched);

  bool canUndo() const;
  bool canRedo() const;
  /// The labels of the entry undo (redo) would revert (re-apply); empty when none.
  std::string undoLabel() const;
  std::string redoLabel() const;
  /// Reverts the last entry on `d` (the document as the last record or redo left it). False when none.
  bool undo(Document& d);
  bool redo(Document& d);

  /// The document as it stands now is the saved file.
  void markSaved();
  /// Whether the document differs from the saved file (true when the saved state was dropped or never set
  /// and any change has been recorded; false for a new history never marked).
  bool dirty() const;
  /// Forgets every entry. dirty() keeps its value: after opening or creating a document call markSaved() too
  /// (or make a new History).
  void clear();

  std::size_t size() const { return entries_.size(); }
  /// The approximate memory the entries hold: per entry its label, its curve orders and, per stored curve,
  /// its knots (count × sizeof(Knot)) and strings, plus the fixed sizes of the structures.
  std::size_t bytes() const { return bytes_; }
  /// The labels of every entry, oldest first (for an undo menu); entries [0, position()) are done.
  std::vector<std::string> labels() const;
  std::size_t position() const { return position_; }

 private:
  struct Entry {
    std::string label;
    std::vector<std::int64_t> orderBefore, orderAfter;  ///< Curve ids in order.
    std::vector<Curve> before, after;                   ///< The touched curves (present on that side).
    std::size_t bytes = 0;
  };
  /// Sets d's curves to `order`, taking each from `curves` when it is there and from d otherwise. False (d
  /// unchanged) when an id is in neither: d is not the document this history left.
  static bool apply(Document& d, const std::vector<std::int64_t>& order, const std::vector<Curve>& curves);
  void trim();
  std::ptrdiff_t done() const { return dropped_ + static_cast<std::ptrdiff_t>(position_); }

  std::deque<Entry> entries_;
  std::size_t position_ = 0;  ///< Entries [0, position_) are done; the rest can be redone.
  std::size_t maxEntries_, maxBytes_, bytes_ = 0;
  /// How many entries were done when the document was saved; none when that state is gone.
  std::optional<std::ptrdiff_t> saved_ = 0;
  std::ptrdiff_t dropped_ = 0;  ///< Entries trimmed from the front (so saved_ keeps its meaning).
};

}  // namespace continuum::core
