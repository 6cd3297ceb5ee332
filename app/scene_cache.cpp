#include "app/scene_cache.hpp"

#include "app/overlay_scene.hpp"

#include <algorithm>
#include <chrono>

#include "render/flatten.hpp"

namespace continuum::app {
namespace {

using core::Vec2;

/// Pixels added to every margin of the chunk tests, beyond what the parts' own tests use: a chunk kept
/// that need not be costs a little work, a chunk dropped that should not be would lose a piece.
constexpr double kChunkSlackPx = 1.0;

bool sameView(const SceneView& a, const SceneView& b) {
  return a.view.canvas() == b.view.canvas() && a.view.centre() == b.view.centre() && a.view.scale() == b.view.scale() &&
         a.pixelRatio == b.pixelRatio;
}

/// Whether the view-independent data (which combs are drawn, their scale) may differ.
bool sameData(const SceneOptions& a, const SceneOptions& b) {
  return a.comb == b.comb && a.combScale == b.combScale && a.editorStyle == b.editorStyle;
}

/// Whether the parts of a chunk may differ for one view (besides the grid, which the scene draws alone).
bool sameMarks(const SceneOptions& a, const SceneOptions& b) {
  return a.knots == b.knots && a.polygon == b.polygon && a.strokeWidthPx == b.strokeWidthPx && a.uiScale == b.uiScale &&
         a.selected == b.selected && a.hovered == b.hovered;
}

/// The box of a world box's corners in pixels (the map is monotone along each axis).
core::Box<2> pixelBox(const core::Box<2>& world, const render::PixelMap& map) {
  core::Box<2> box;
  box.add(map.toPixels(world.lo));
  box.add(map.toPixels(world.hi));
  return box;
}

bool meets(const core::Box<2>& b, double margin, const render::ScreenRect& r) {
  return !(b.hi.x + margin < r.x || b.lo.x - margin > r.x + r.width || b.hi.y + margin < r.y ||
           b.lo.y - margin > r.y + r.height);
}

template <class T>
void appendCopy(std::vector<T>& to, const std::vector<T>& from) {
  to.insert(to.end(), from.begin(), from.end());
}

/// The next of `used` elements of `v`, whose storage it reuses if it has one there (the scene is assembled
/// over the last one: copying into storage of the right size costs no allocation and no page faults).
template <class T>
T& next(std::vector<T>& v, std::size_t& used) {
  if (used == v.size()) v.emplace_back();
  return v[used++];
}

void clearSet(render::SegmentSet& set, const render::SegmentSet& style) {
  set.a.clear();
  set.b.clear();
  set.widthPx = style.widthPx;
  set.colour = style.colour;
}

}  // namespace

double SceneCache::combScale(std::size_t curve) const {
  return curve < curves_.size() && curves_[curve].comb.on ? curves_[curve].comb.scale : 0.0;
}

bool SceneCache::sameShape(const core::Document& doc) const {
  if (doc.curves.size() != curves_.size()) return false;
  for (std::size_t i = 0; i < curves_.size(); ++i) {
    const core::Curve& c = doc.curves[i];
    const CurveState& s = curves_[i];
    if (c.knots.size() != s.knots || c.closed != s.closed || !(c.comb == s.combSettings) || c.style.width != s.width)
      return false;
  }
  return true;
}

void SceneCache::computeBounds(const core::Curve& curve, const CurveState& state, Chunk& chunk) const {
  const std::size_t n = app::segmentCount(curve), size = curve.knots.size();
  chunk.box = {};
  for (std::size_t s = chunk.first; s < chunk.last; ++s) {
    const core::Knot &a = curve.knots[s], &b = curve.knots[(s + 1) % size];
    chunk.box.add(a.p), chunk.box.add(a.out), chunk.box.add(b.in), chunk.box.add(b.p);
  }
  for (std::size_t i = chunk.firstKnot; i < chunk.lastKnot; ++i) {
    const core::Knot& k = curve.knots[i];
    chunk.box.add(k.p);
    if (curve.closed || i > 0) chunk.box.add(k.in);
    if (curve.closed || i + 1 < size) chunk.box.add(k.out);
  }
  chunk.combBox = chunk.box;
  chunk.tooth = 0.0;
  if (!state.comb.on) return;
  for (std::size_t s = chunk.first; s < chunk.last; ++s)
    chunk.tooth = std::max(chunk.tooth, state.comb.longestTooth(s));
  if (chunk.first > 0 || curve.closed) {  // The tick at its first joint runs from the tip of the segment before.
    const std::size_t before = (chunk.first + n - 1) % n;
    chunk.combBox.add(curve.knots[before].p);
    chunk.combBox.add(curve.knots[before].out);
    chunk.tooth = std::max(chunk.tooth, state.comb.longestTooth(before));
  }
}

void SceneCache::rebuild(const core::Document& doc) {
  stats_.rebuilt = true;
  curves_.assign(doc.curves.size(), {});
  for (std::size_t ci = 0; ci < doc.curves.size(); ++ci) {
    const core::Curve& curve = doc.curves[ci];
    CurveState& state = curves_[ci];
    state.knots = curve.knots.size();
    state.closed = curve.closed;
    state.combSettings = curve.comb;
    state.width = curve.style.width;
    state.comb = curveComb(curve, options_);
    const std::size_t n = app::segmentCount(curve);
    if (state.comb.on) stats_.recomputedSegments += n;
    state.chunks.resize((n + kChunkSegments - 1) / kChunkSegments);
    for (std::size_t c = 0; c < state.chunks.size(); ++c) {
      Chunk& chunk = state.chunks[c];
      chunk.first = chunk.firstKnot = c * kChunkSegments;
      chunk.last = chunk.lastKnot = std::min(n, chunk.first + kChunkSegments);
      if (chunk.last == n && !curve.closed) chunk.lastKnot = curve.knots.size();  // The end knot of an open curve.
      computeBounds(curve, state, chunk);
    }
  }
}

bool SceneCache::applyRange(const core::Document& doc, const SegmentRange& range, std::vector<ChunkRef>& dirty) {
  if (range.curve < 0 || static_cast<std::size_t>(range.curve) >= doc.curves.size() || range.first < 0 ||
      range.count < 0)
    return false;
  const core::Curve& curve = doc.curves[range.curve];
  CurveState& state = curves_[range.curve];
  const std::size_t n = app::segmentCount(curve), first = static_cast<std::size_t>(range.first);
  if (n == 0) return range.count == 0;
  if (first >= n || (!curve.closed && first + static_cast<std::size_t>(range.count) > n)) return false;
  const std::size_t count = std::min(n, static_cast<std::size_t>(range.count));
  const auto mark = [&](std::size_t s) {
    Chunk& chunk = state.chunks[s / kChunkSegments];
    if (!chunk.dirty) dirty.push_back({static_cast<std::size_t>(range.curve), s / kChunkSegments});
    chunk.dirty = true;
  };
  for (std::size_t j = 0; j < count; ++j) {
    const std::size_t s = (first + j) % n;
    if (state.comb.on) state.comb.segments[s] = segmentCurvature(curve, s, state.comb.density);
    // The chunk of the segment, and the one after it (which draws the tick at its end and its end knot).
    mark(s);
    if (s + 1 < n || curve.closed) mark((s + 1) % n);
  }
  if (state.comb.on) stats_.recomputedSegments += count;
  return true;
}

void SceneCache::test(const CurveState& state, Chunk& chunk, const PartEmitter& emitter, float widthPx) {
  ++stats_.testedChunks;
  const render::PixelMap& map = *emitter.map();
  const render::ScreenRect& canvas = map.canvas();
  chunk.marks = meets(pixelBox(chunk.box, map), emitter.marksReachPx(widthPx) + kChunkSlackPx, canvas);
  const double tooth = chunk.tooth * map.pixelsPerUnit() * (1.0 + 1e-6);
  chunk.visible = chunk.marks || (state.comb.on && meets(pixelBox(chunk.combBox, map),
                                                         tooth + emitter.combReachPx() + kChunkSlackPx, canvas));
}

void SceneCache::emit(const core::Curve& curve, const CurveState& state, Chunk& chunk) {
  // Glyph merging within the chunk only needs the pixels its knots and handles can fall in.
  const render::PixelMap map(options_.view->view, options_.view->pixelRatio > 0.0 ? options_.view->pixelRatio : 1.0);
  const core::Box<2> px = pixelBox(chunk.box, map);
  const render::ScreenRect cells{px.lo.x - 1.0, px.lo.y - 1.0, px.hi.x - px.lo.x + 2.0, px.hi.y - px.lo.y + 2.0};
  PartEmitter emitter(options_, options_.view, cells);
  chunk.part = {};
  emitter.comb(curve, state.comb, chunk.first, chunk.last, chunk.part);
  emitter.dropHiddenEnvelopes(chunk.part);
  if (chunk.marks) emitter.marks(curve, chunk.firstKnot, chunk.lastKnot, chunk.part);
  chunk.emitted = true;
  stats_.emittedSegments += chunk.last - chunk.first;
}

void SceneCache::assemble(const core::Document& doc) {
  // This emitter merges the glyphs and handle lines of all chunks, in the scene's order, as a whole build does.
  PartEmitter emitter(options_, options_.view);
  const render::Scene empty = emitter.emptyScene();
  scene_.background = empty.background;
  scene_.grid = empty.grid;
  std::size_t polylines = 0, teethSets = 0, tickSets = 0, curves = 0;
  scene_.glyphs.clear();
  for (std::size_t ci = 0; ci < doc.curves.size(); ++ci) {
    const core::Curve& curve = doc.curves[ci];
    const CurveState& state = curves_[ci];
    if (state.visible.empty()) continue;
    stats_.visibleChunks += state.visible.size();

    // The comb: envelopes (joined across chunk ends), one set of teeth and one of ticks.
    const CurvePart& front = state.chunks[state.visible.front()].part;
    render::SegmentSet& teeth = next(scene_.combTeeth, teethSets);
    render::SegmentSet& ticks = next(scene_.ticks, tickSets);
    clearSet(teeth, front.teeth);
    clearSet(ticks, front.ticks);
    const Chunk* before = nullptr;
    for (std::size_t c : state.visible) {
      const Chunk& chunk = state.chunks[c];
      stats_.visibleSegments += chunk.last - chunk.first;
      if (before && before + 1 == &chunk)
        if (auto join = PartEmitter::envelopeJoin(before->part, chunk.part, options_.widthScale()))
          next(scene_.polylines, polylines) = *join;
      for (std::size_t i = 0; i < chunk.part.handleLinesFrom; ++i)
        next(scene_.polylines, polylines) = chunk.part.polylines[i];
      appendCopy(teeth.a, chunk.part.teeth.a), appendCopy(teeth.b, chunk.part.teeth.b);
      appendCopy(ticks.a, chunk.part.ticks.a), appendCopy(ticks.b, chunk.part.ticks.b);
      before = &chunk;
    }
    if (teeth.a.empty()) --teethSets;
    if (ticks.a.empty()) --tickSets;

    // Of the chunks whose marks reach the canvas: handle lines, the stroke, handle dots and knot glyphs.
    marked_.clear();
    for (std::size_t c : state.visible)
      if (state.chunks[c].marks) marked_.push_back(c);
    for (std::size_t c : marked_) {
      const CurvePart& part = state.chunks[c].part;
      stats_.markedSegments += state.chunks[c].last - state.chunks[c].first;
      for (std::size_t i = part.handleLinesFrom; i < part.polylines.size(); ++i)
        if (emitter.keepHandleLine(part.polylines[i], curve.knots[part.handleLineKnots[i - part.handleLinesFrom]].p))
          next(scene_.polylines, polylines) = part.polylines[i];
    }

    // The stroke: whole, or one per run of consecutive chunks (a closed curve's run through knot 0 joined).
    const std::size_t n = app::segmentCount(curve), chunks = state.chunks.size();
    const std::vector<std::size_t>& v = marked_;
    if (v.size() == chunks) {
      if (!emitter.stroke(curve, 0, n, next(scene_.curves, curves))) --curves;
    } else if (!v.empty()) {
      const bool wraps = curve.closed && v.front() == 0 && v.back() == chunks - 1;
      std::size_t start = 0;  // Of the first run (in v) that does not continue one before it.
      if (wraps)
        while (start < v.size() && v[start] == start) ++start;
      for (std::size_t r = start; r < start + v.size();) {
        std::size_t end = r + 1;  // The run is v[r .. end) (indices into v taken modulo its size).
        while (end < start + v.size() && (v[(end - 1) % v.size()] + 1) % chunks == v[end % v.size()]) ++end;
        const Chunk &a = state.chunks[v[r % v.size()]], &b = state.chunks[v[(end - 1) % v.size()]];
        const std::size_t count = (b.last + n - a.first - 1) % n + 1;
        if (!emitter.stroke(curve, a.first, count, next(scene_.curves, curves))) --curves;
        r = end;
      }
    }

    for (std::size_t c : marked_) {
      const CurvePart& part = state.chunks[c].part;
      for (std::size_t i = 0; i < part.knotGlyphsFrom; ++i)
        if (emitter.keepHandleDot(part.glyphs[i])) scene_.glyphs.push_back(part.glyphs[i]);
    }
    for (std::size_t c : marked_) {
      const CurvePart& part = state.chunks[c].part;
      for (std::size_t i = part.knotGlyphsFrom; i < part.glyphs.size(); ++i)
        if (emitter.keepKnotGlyph(part.glyphs[i])) scene_.glyphs.push_back(part.glyphs[i]);
    }
  }
  scene_.polylines.resize(polylines);
  scene_.combTeeth.resize(teethSets);
  scene_.ticks.resize(tickSets);
  scene_.curves.resize(curves);
  if (options_.editorStyle) appendOverlays(doc, options_, options_.view, scene_);
}

const render::Scene& SceneCache::update(const core::Document& doc, const SceneOptions& options,
                                        const SceneChanges& changes) {
  using Clock = std::chrono::steady_clock;
  const auto seconds = [](Clock::duration d) { return std::chrono::duration<double>(d).count(); };
  const Clock::time_point start = Clock::now();
  stats_ = {};
  if (!options.view) {
    valid_ = false;
    curves_.clear();
    scene_ = buildScene(doc, options);
    stats_.rebuilt = true;
    return scene_;
  }
  bool rebuildAll = !valid_ || changes.all || !sameData(options, options_) || !sameShape(doc);
  bool reemit = rebuildAll || !sameView(*options.view, *options_.view) || !sameMarks(options, options_);
  options_ = options;
  valid_ = true;

  std::vector<ChunkRef> dirty;
  if (!rebuildAll) {
    for (const SegmentRange& range : changes.ranges) {
      if (!applyRange(doc, range, dirty)) {
        rebuildAll = true;
        break;
      }
    }
  }
  if (rebuildAll) {
    rebuild(doc);
    dirty.clear();
    reemit = true;
  }
  for (const ChunkRef& r : dirty) {
    Chunk& chunk = curves_[r.curve].chunks[r.chunk];
    computeBounds(doc.curves[r.curve], curves_[r.curve], chunk);
    chunk.emitted = chunk.dirty = false;
  }

  // Which chunks reach the canvas: every one tested when the view (or everything) changed, else the changed
  // ones.
  const PartEmitter margins(options_, options_.view);
  if (reemit) {
    for (std::size_t ci = 0; ci < curves_.size(); ++ci) {
      CurveState& state = curves_[ci];
      const float width = margins.strokeWidthOf(doc.curves[ci]);
      state.visible.clear();
      for (std::size_t c = 0; c < state.chunks.size(); ++c) {
        Chunk& chunk = state.chunks[c];
        test(state, chunk, margins, width);
        chunk.emitted = false;
        if (chunk.visible)
          state.visible.push_back(c);
        else
          chunk.part = {};
      }
    }
  } else {
    for (const ChunkRef& r : dirty) {
      CurveState& state = curves_[r.curve];
      Chunk& chunk = state.chunks[r.chunk];
      const bool was = chunk.visible;
      test(state, chunk, margins, margins.strokeWidthOf(doc.curves[r.curve]));
      if (chunk.visible != was) {
        const auto at = std::lower_bound(state.visible.begin(), state.visible.end(), r.chunk);
        if (chunk.visible)
          state.visible.insert(at, r.chunk);
        else
          state.visible.erase(at);
      }
      if (!chunk.visible) chunk.part = {};
    }
  }

  const Clock::time_point dataDone = Clock::now();
  for (std::size_t ci = 0; ci < curves_.size(); ++ci)
    for (std::size_t c : curves_[ci].visible)
      if (!curves_[ci].chunks[c].emitted) emit(doc.curves[ci], curves_[ci], curves_[ci].chunks[c]);
  const Clock::time_point emitDone = Clock::now();
  assemble(doc);
  stats_.dataSeconds = seconds(dataDone - start);
  stats_.emitSeconds = seconds(emitDone - dataDone);
  stats_.assembleSeconds = seconds(Clock::now() - emitDone);
  return scene_;
}

}  // namespace continuum::app
