// The canvas's scene kept up to date while the document changes: what a pointer move changed (ranges of
// segments, SceneChanges) is rebuilt, what the view shows is assembled, the rest is kept.
//
// Each curve is cut into chunks of kChunkSegments consecutive segments. Of every segment the cache keeps
// what does not depend on the view (its comb curvature, CurveComb); of every chunk its world bounds (the
// control points of its segments and the handles of its knots, and for the comb the segment before it, whose
// tick at the joint it draws, with its longest tooth) and, while it reaches the canvas, its parts
// (PartEmitter: teeth, ticks and envelopes of its segments, handle lines and glyphs of its knots) for the
// current view. An update
//  - rebuilds everything on changes.all, on the first call, when the document's shape (curves, knot counts,
//    closed, a curve's comb settings or width) or what the comb data depend on (SceneOptions::comb,
//    combScale, editorStyle) changed;
//  - otherwise recomputes the curvature of the segments in the ranges and the bounds of the chunks that
//    depend on them (a chunk draws the knot at its start and the tick before its first segment, so it
//    depends on the segment before it too), and emits those chunks again if they reach the canvas;
//  - on a change of view or of what only the marks depend on (selection, hover, glyph scale, layers) emits
//    every chunk that reaches the canvas again, keeping the curvature;
// then assembles the scene from the chunks that reach the canvas (their strokes, handles and glyphs only
// of the chunks whose marks reach it, not just their comb), over the last scene's storage. Which chunks
// reach it is tested on the chunk bounds: over every chunk when the view changed, else over the chunks that
// changed, so that a move costs what changed and what is visible, not the length of the curve.
//
// While ranges arrive (a drag), each curve's automatic comb scale stays the one of the last full build: it
// depends on the greatest curvature of the whole curve, and it holding still is what makes an update
// incremental (and keeps the comb from breathing under the pointer). The next full build (the end of the
// drag records an edit, changes.all) recomputes it.
//
// The scene equals buildScene(doc, options) with combScale = combScale(i) for every curve but in these
// ways, all invisible or bounded:
//  - a curve of which some chunks do not reach the canvas is stroked as one open CurveStroke per run of
//    chunks that do (a closed curve's run through knot 0 joined), which the renderer draws as it draws the
//    whole stroke: it drops the same pieces and breaks its runs there (render::flattenCubics), but that
//    through knot 0 it may merge away the polyline's vertex at knot 0 (within the flattening tolerance);
//  - sub-pixel comb teeth and ticks merge within a chunk, not across its ends: at a chunk end a place
//    (kMergePx) may be split in two, each part keeping its teeth of extreme curvature (or all of them, at most
//    kTeethPerPixel) where a whole build keeps two, and the renderer's thinning (render::SegmentThinner) goes
//    on from the tooth before the chunk as if it had been drawn; so a chunk end adds at most
//    2 kTeethPerPixel + 1 teeth, and as many ticks. Where chunks are finer than a pixel (zoomed far out,
//    over kChunkSegments segments a pixel) each keeps its own extremes: a 10⁵-segment circle 690 px long
//    keeps 3120 teeth and 1563 ticks where a whole build keeps 1121 and 558; the teeth added start within a
//    pixel of the extremes kept and are no longer, so they ink (nearly) the same pixels, darker where they
//    overlap. The tip envelope is joined across chunk ends as a whole build joins it
//    (PartEmitter::envelopeJoin), through tips that may differ;
//  - strokes keep the curve's own Bezier points, where a whole build through a view flattens runs of
//    segments smaller than a pixel into straight pieces (memory follows the pixels for `render`); both stay
//    within the renderer's flattening tolerance of the curve;
//  - tip envelopes of which no piece reaches the canvas are left out (the renderer draws nothing of them);
//  - nothing else: knot glyphs, handle dots and sub-pixel handle lines are merged per cell
//    (SceneOptions::view) over the whole scene, in its order, as a whole build merges them.
// Where no teeth or ticks are closer than render::kSegmentSpacingPx the teeth, ticks and envelopes are exactly
// those of a whole build.
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "app/controller.hpp"
#include "app/scene_builder.hpp"
#include "render/scene.hpp"

namespace continuum::app {

class SceneCache {
 public:
  /// Segments per chunk: a 10⁶-segment curve is ~16k chunk boxes, and one knot's move emits one or two
  /// chunks again.
  static constexpr std::size_t kChunkSegments = 64;

  /// What the last update did.
  struct Stats {
    bool rebuilt = false;                ///< Started afresh (the curvature of every segment computed).
    std::size_t recomputedSegments = 0;  ///< Segments whose comb curvature was computed.
    std::size_t testedChunks = 0;        ///< Chunk boxes tested against the canvas.
    std::size_t emittedSegments = 0;     ///< Segments of the chunks whose parts were emitted.
    std::size_t visibleChunks = 0;       ///< Chunks in the scene (their comb or their marks reach the canvas).
    std::size_t visibleSegments = 0;     ///< Their segments.
    std::size_t markedSegments = 0;      ///< Segments of the chunks whose stroke and marks reach the canvas.
    /// Seconds spent on the data (curvature, bounds, which chunks reach the canvas), on emitting chunks, on
    /// assembling the scene.
    double dataSeconds = 0.0, emitSeconds = 0.0, assembleSeconds = 0.0;
  };

  /// The scene of `doc` for `options` through options.view, after `changes` (what changed in `doc` since the
  /// last call). Without options.view, buildScene(doc, options), and the next call rebuilds everything.
  const render::Scene& update(const core::Document& doc, const SceneOptions& options, const SceneChanges& changes);
  const render::Scene& scene() const { return scene_; }
  const Stats& stats() const { return stats_; }
  /// The comb scale curve `curve` is drawn with (world units²; 0 without a comb).
  double combScale(std::size_t curve) const;

 private:
  struct Chunk {
    std::size_t first = 0, last = 0;          ///< Segments [first, last).
    std::size_t firstKnot = 0, lastKnot = 0;  ///< Knots [firstKnot, lastKnot) it draws the marks of.
    core::Box<2> box;                         ///< World: its segments' control points, its knots' handles.
    core::Box<2> combBox;                     ///< box and the segment before it.
    double tooth = 0.0;                       ///< World: the longest tooth of those segments.
    bool visible = false;                     ///< Reaches the canvas (its comb or its marks).
    bool marks = false;                       ///< Its stroke, handles or knots reach the canvas.
    bool emitted = false;                     ///< `part` is up to date.
    bool dirty = false;                       ///< Changed in this update.
    CurvePart part;
  };
  /// One curve: its comb data, its chunks, and what the document's curve looked like when they were made.
  struct CurveState {
    CurveComb comb;
    std::vector<Chunk> chunks;
    std::vector<std::size_t> visible;  ///< Indices of the chunks that reach the canvas, ascending.
    std::size_t knots = 0;
    bool closed = false;
    core::CombSettings combSettings;
    double width = 0.0;
  };

  struct ChunkRef {
    std::size_t curve = 0, chunk = 0;
  };

  bool sameShape(const core::Document& doc) const;
  void rebuild(const core::Document& doc);
  /// Recomputes the curvature of the range's segments and lists the chunks that depend on them in `dirty`.
  /// False when the range does not fit the document (then everything is rebuilt).
  bool applyRange(const core::Document& doc, const SegmentRange& range, std::vector<ChunkRef>& dirty);
  void computeBounds(const core::Curve& curve, const CurveState& state, Chunk& chunk) const;
  /// Sets chunk.visible and chunk.marks for the current view.
  void test(const CurveState& state, Chunk& chunk, const PartEmitter& emitter, float widthPx);
  void emit(const core::Curve& curve, const CurveState& state, Chunk& chunk);
  void assemble(const core::Document& doc);

  bool valid_ = false;
  SceneOptions options_;  ///< Of the last update, with its view.
  std::vector<CurveState> curves_;
  std::vector<std::size_t> marked_;  ///< Scratch: the visible chunks of one curve whose marks reach the canvas.
  render::Scene scene_;
  Stats stats_;
};

}  // namespace continuum::app
