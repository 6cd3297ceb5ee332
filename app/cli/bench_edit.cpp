// `continuum bench edit FILE [--size WxH] [--view x0,y0,x1,y1] [--comb] [--overlays]` (FORMAT.md): the CPU side of
// one pointer move of a drag in the editor — the model update (the controller: `enforce`, or the incremental
// re-interpolation of an interpolate curve) plus bringing the canvas's scene up to date for the view — against
// the naive path measured in the same run: a full re-solve of the curve and a full rebuild of the scene.
// With --overlays: the CPU side of one frame of the playing parameter cursor with every overlay on, against
// the same frame without overlays, in the same run.
#include "app/cli/bench_edit.hpp"

#include <cmath>
#include <cstdio>
#include <iostream>

#include <glm/geometric.hpp>

#include "app/cli/timing.hpp"
#include "app/cli/verbs.hpp"
#include "app/controller.hpp"
#include "app/curvature_plot.hpp"
#include "app/options.hpp"
#include "app/overlay_scene.hpp"
#include "app/scene_cache.hpp"
#include "core/c2_runs.hpp"
#include "core/io/document_io.hpp"
#include "core/kinematics.hpp"

namespace continuum::app {
namespace {

constexpr const char* kBenchEditUsage =
    "usage: continuum bench edit FILE [--size WxH] [--view x0,y0,x1,y1] [--comb] [--overlays]\n"
    "\n"
    "Opens FILE as the editor does (a fit input becomes an interpolate curve) and times one pointer move of a\n"
    "drag of knot floor(n/2) of the first curve, alternately +-1e-3 x extent: the model update plus bringing\n"
    "the canvas's scene up to date for the view (default: the document's view on a --size canvas, default\n"
    "1200x800); and, in the same run, the naive path: a full re-solve and a full rebuild of the scene.\n"
    "  --comb       curvature combs on every curve\n"
    "  --overlays   instead: one frame of the playing parameter cursor on the first curve with every overlay\n"
    "               on (the scene's and the CPU side of the panel's: numbers, hodograph, stacked plots), and\n"
    "               the same frame without overlays, interleaved\n"
    "Prints: edit n=<knots> median_s=<seconds> naive_s=<seconds>, then two lines of per-stage medians and\n"
    "counts; with --overlays: overlays n=<knots> plain_s=<s> overlays_s=<s> difference_s=<s>, then one line\n"
    "of stages (docs/cli.md).\n"
    "Exit codes: 0 success, 2 usage or input error, 1 internal failure (including a failed check).\n";

/// The full re-solve of a curve: interpolate curves are re-interpolated, handles curves get every C² run solved.
core::Status resolveFully(core::Curve& c) {
  if (c.kind == core::CurveKind::Interpolate) return core::deriveInterpolation(c);
  return core::solveC2Runs(c);
}

// The editor's constants the overlay frame follows (app/editor.hpp, not included here): a sweep of the cursor
// over the whole curve takes this long at speed 1, and a frame is a 60th of a second.
constexpr double kSecondsPerSweep = 8.0;
constexpr double kFrameSeconds = 1.0 / 60.0;
constexpr int kPlotWidthPx = 1200;

/// What the editor's panel computes each frame for the overlays before ImGui draws it (editor_overlays.cpp,
/// editor_plot.cpp): the cursor's curve and spline (advancing the cursor, the hodograph inset), the numbers'
/// readout, the hodograph polygon, and the stacked plots' series update, marker and layout.
struct PanelWork {
  PlotSeries series;
  std::size_t sink = 0;  ///< Keeps the results alive.

  void run(const core::Document& doc, const core::Curve& curve) {
    const core::BezierSpline2 spline = core::toSpline(curve);  // The hodograph inset's cursorCurve.
    const core::CursorKinematics k = core::cursorKinematics(spline, doc.overlays.t);
    sink += core::hodographPolygon(spline, k.after.segment).size();
    const OverlayReadout r = overlayReadout(doc);  // The numbers.
    sink += r.cursor ? 1 : 0;
    series.update(curve, kPlotWidthPx);
    const core::BezierSpline2 plotted = core::toSpline(curve);  // drawPlot's marker.
    const core::SplineParam marker = core::locate(plotted, doc.overlays.t);
    sink += static_cast<std::size_t>(marker.segment);
    const float height = 120.0f;
    const PlotQuantity quantities[] = {PlotQuantity::Speed, PlotQuantity::Curvature, PlotQuantity::Curvature};
    const PlotAxis axes[] = {PlotAxis::T, PlotAxis::T, PlotAxis::ArcLength};
    for (int i = 0; i < 3; ++i) {
      const PlotFrame frame{0.0f, height * static_cast<float>(i), float(kPlotWidthPx),
                            height * static_cast<float>(i + 1)};
      const PlotMapping mapping = plotMapping(series, axes[i], series.range(quantities[i]), frame, quantities[i]);
      sink += layoutPlot(series, mapping).points.size();
    }
  }
};

int benchOverlays(cli::Verb& verb, const core::Document& opened, SceneOptions options, std::ostream& out) {
  core::Document doc = opened;
  const core::Curve& first = doc.curves[0];
  const int n = static_cast<int>(first.knots.size());
  const core::BezierSpline2 spline = core::toSpline(first);
  if (spline.segments.empty()) return verb.fail("the first curve has no segment");
  const double t0 = spline.knots.front(), t1 = spline.knots.back(), span = t1 - t0;

  core::OverlaySettings all;
  all.curve = first.id;
  all.t = t0;
  all.particle = all.decasteljau = all.hodograph = all.parameterizations = all.influence = true;
  all.construction = first.knots[static_cast<std::size_t>(n / 2)].id;
  all.plots.speed = all.plots.curvature = all.plots.arcLength = true;

  // Two editors' worth of state, one per mode, so that neither disturbs the other's caches.
  Controller plainController, overlayController;
  doc.overlays = {};
  plainController.setDocument(doc);
  doc.overlays = all;
  overlayController.setDocument(doc);
  SceneCache plainCache, overlayCache;
  (void)plainCache.update(plainController.document(), options, plainController.takeSceneChanges());
  (void)overlayCache.update(overlayController.document(), options, overlayController.takeSceneChanges());
  PanelWork panel;

  std::vector<double> plain, overlays, scene, editor;
  auto plainOnce = [&] {
    const auto a = cli::Clock::now();
    (void)plainCache.update(plainController.document(), options, plainController.takeSceneChanges());
    plain.push_back(cli::seconds(cli::Clock::now() - a));
  };
  auto overlayOnce = [&] {
    const auto a = cli::Clock::now();
    // Editor::advanceCursor: one frame's step of the cursor (its curve found and its spline made).
    const core::Document& d = overlayController.document();
    const core::Curve& curve = d.curves[0];
    const core::BezierSpline2 s = core::toSpline(curve);
    core::OverlaySettings o = d.overlays;
    o.t += kFrameSeconds * span / kSecondsPerSweep;
    if (o.t > s.knots.back()) o.t = curve.closed ? s.knots.front() + std::fmod(o.t - t0, span) : s.knots.front();
    overlayController.setOverlays(o);
    const auto b = cli::Clock::now();
    panel.run(overlayController.document(), overlayController.document().curves[0]);
    const auto c = cli::Clock::now();
    (void)overlayCache.update(overlayController.document(), options, overlayController.takeSceneChanges());
    const auto e = cli::Clock::now();
    overlays.push_back(cli::seconds(e - a));
    editor.push_back(cli::seconds((b - a) + (c - b)));
    scene.push_back(cli::seconds(e - c));
  };
  for (int warm = 0; warm < 3; ++warm) plainOnce(), overlayOnce();
  plain.clear(), overlays.clear(), scene.clear(), editor.clear();
  const auto begin = cli::Clock::now();
  while (plain.size() < 5 || cli::seconds(cli::Clock::now() - begin) < 1.0) plainOnce(), overlayOnce();

  const double p = cli::median(plain), o = cli::median(overlays);
  char line[256];
  std::snprintf(line, sizeof line, "overlays n=%d plain_s=%.6e overlays_s=%.6e difference_s=%.6e\n", n, p, o, o - p);
  out << line;
  std::snprintf(line, sizeof line, "stages scene_s=%.6e panel_s=%.6e frames=%zu scene_curves=%zu\n", cli::median(scene),
                cli::median(editor), plain.size(), overlayCache.scene().curves.size());
  out << line;
  return out.good() ? 0 : 1;
}

int benchEdit(const std::vector<std::string>& args, std::istream& in, std::ostream& out, std::ostream& err) {
  cli::Verb verb("bench edit", kBenchEditUsage, in, out, err);
  auto parsed = verb.parse(args, {"size", "view"}, {"comb", "overlays"});
  if (!parsed) return verb.exitCode();
  if (parsed->positional.size() != 1) return verb.fail("expected `bench edit FILE` (see continuum bench edit --help)");
  render::Size size{1200, 800};
  if (auto s = parsed->value("size")) {
    auto v = parseSize(*s);
    if (!v) return verb.fail(v.error().message);
    size = *v;
  }
  std::optional<core::WorldRect> asked;
  if (auto s = parsed->value("view")) {
    auto v = parseView(*s);
    if (!v) return verb.fail(v.error().message);
    asked = *v;
  }
  auto text = verb.readOneInput(*parsed);
  if (!text) return verb.fail(text.error().message);
  auto opened = core::openInput(*text);
  if (!opened) return verb.fail(opened.error().message);
  core::Document doc = std::move(opened->document);
  if (doc.curves.empty() || doc.curves[0].knots.size() < 3) return verb.fail("the first curve needs at least 3 knots");

  const core::WorldRect r = asked.value_or(doc.view);
  core::Box<2> box;
  box.add({r.x0, r.y0});
  box.add({r.x1, r.y1});
  const render::View view =
      render::View::fitting(box, render::ScreenRect{0, 0, double(size.width), double(size.height)});
  SceneOptions options;  // As the editor's canvas (at UI scale 1 on a pixel ratio of 1).
  options.editorStyle = true;
  options.comb = parsed->flag("comb");
  options.view = SceneView{view, 1.0};
  if (parsed->flag("overlays")) return benchOverlays(verb, doc, options, out);

  const core::Curve& curve = doc.curves[0];
  const int n = static_cast<int>(curve.knots.size());
  const int j = n / 2;
  core::Box<2> bounds;
  for (const core::Knot& k : curve.knots) bounds.add(k.p);
  const core::Vec2 offset{1e-3 * bounds.extent(), 0.0};
  const core::Vec2 home = curve.knots[j].p;

  // The editor's path: the controller gets the press and the moves; the scene cache follows its changes.
  Controller controller;
  controller.setDocument(doc);
  SceneCache cache;
  (void)cache.update(controller.document(), options, controller.takeSceneChanges());
  controller.pointerDown(view, view.toScreen(home), Button::Left, {}, 0.0);
  if (controller.selection().count(curve.knots[j].id) == 0)
    return verb.fail("the pointer does not reach knot " + std::to_string(j) + " in this view (another is nearer)");
  // A first move beyond the click slop starts the drag.
  controller.pointerMove(view, view.toScreen(home) + core::Vec2{2 * Controller::kClickSlopPx, 0.0}, {});
  // The selection and hover the editor would draw: the pressed knot.
  options.selected = controller.selection();
  options.hovered = controller.hoveredKnot();
  int parity = 0;
  std::vector<double> model, scene, total, data, emit, assemble;
  std::size_t emitted = 0, tested = 0;
  bool rebuilt = false;
  auto moveOnce = [&] {
    parity ^= 1;
    const core::Vec2 to = view.toScreen(parity ? home + offset : home - offset);
    const auto t0 = cli::Clock::now();
    controller.pointerMove(view, to, {});
    const auto t1 = cli::Clock::now();
    options.selected = controller.selection();
    options.hovered = controller.hoveredKnot();
    (void)cache.update(controller.document(), options, controller.takeSceneChanges());
    const auto t2 = cli::Clock::now();
    model.push_back(cli::seconds(t1 - t0));
    scene.push_back(cli::seconds(t2 - t1));
    total.push_back(cli::seconds(t2 - t0));
    const SceneCache::Stats& st = cache.stats();
    data.push_back(st.dataSeconds), emit.push_back(st.emitSeconds), assemble.push_back(st.assembleSeconds);
    emitted = std::max(emitted, st.emittedSegments), tested = std::max(tested, st.testedChunks);
    rebuilt = rebuilt || st.rebuilt;
  };
  for (int warm = 0; warm < 4; ++warm) moveOnce();
  model.clear(), scene.clear(), total.clear(), data.clear(), emit.clear(), assemble.clear();
  emitted = tested = 0;
  rebuilt = false;
  const auto begin = cli::Clock::now();
  while (total.size() < 5 || cli::seconds(cli::Clock::now() - begin) < 0.5) moveOnce();
  for (const StatusLine& line : controller.takeStatus())
    if (line.severity != Severity::Info) return verb.fail("the drag was refused: " + line.text, 2);

  // The check: the curve as the drag left it equals a full re-solve of its knots.
  core::Curve dragged = controller.document().curves[0];
  core::Curve full = dragged;
  if (dragged.kind == core::CurveKind::Interpolate) {
    // The knots' t are written when the drag ends; compare the handles.
    if (auto st = resolveFully(full); !st) return verb.fail(st.error().message, 1);
    core::Box<2> poly;
    double worst = 0.0;
    for (int i = 0; i < n; ++i) {
      poly.add(full.knots[i].in), poly.add(full.knots[i].out), poly.add(full.knots[i].p);
      const bool hasIn = full.closed || i > 0, hasOut = full.closed || i + 1 < n;
      if (hasIn) worst = std::max(worst, glm::length(full.knots[i].in - dragged.knots[i].in));
      if (hasOut) worst = std::max(worst, glm::length(full.knots[i].out - dragged.knots[i].out));
    }
    if (worst > 1e-12 * poly.extent()) {
      err << "bench edit: the dragged curve differs from a full re-solve by " << worst << "\n";
      return 1;
    }
  }

  // The naive path: a full re-solve of the moved curve and a full rebuild of the scene (what the editor did
  // before the cache).
  core::Document naiveDoc = controller.document();
  std::vector<double> naiveSolve, naiveScene, naive;
  parity = 0;
  render::Scene built;  // As the editor held its scene: the last one is replaced by the new one.
  auto naiveOnce = [&] {
    parity ^= 1;
    core::Curve& c = naiveDoc.curves[0];
    c.knots[j].p = parity ? home + offset : home - offset;
    const auto t0 = cli::Clock::now();
    (void)resolveFully(c);
    const auto t1 = cli::Clock::now();
    built = buildScene(naiveDoc, options);  // For the same view, selection and hover.
    const auto t2 = cli::Clock::now();
    naiveSolve.push_back(cli::seconds(t1 - t0));
    naiveScene.push_back(cli::seconds(t2 - t1));
    naive.push_back(cli::seconds(t2 - t0));
  };
  naiveOnce();
  naiveSolve.clear(), naiveScene.clear(), naive.clear();
  const auto naiveBegin = cli::Clock::now();
  while (naive.size() < 5 || cli::seconds(cli::Clock::now() - naiveBegin) < 0.5) naiveOnce();

  char line[256];
  std::snprintf(line, sizeof line, "edit n=%d median_s=%.6e naive_s=%.6e\n", n, cli::median(total), cli::median(naive));
  out << line;
  std::snprintf(line, sizeof line,
                "stages model_s=%.6e scene_s=%.6e naive_solve_s=%.6e naive_scene_s=%.6e visible_segments=%zu\n",
                cli::median(model), cli::median(scene), cli::median(naiveSolve), cli::median(naiveScene),
                cache.stats().markedSegments);
  out << line;
  // The scene stage's parts (SceneCache::Stats), the most work one move did, and the segments of the chunks
  // assembled (those whose comb alone may reach the canvas too).
  std::snprintf(line, sizeof line,
                "scene data_s=%.6e emit_s=%.6e assemble_s=%.6e emitted_segments=%zu tested_chunks=%zu "
                "assembled_segments=%zu rebuilt=%d\n",
                cli::median(data), cli::median(emit), cli::median(assemble), emitted, tested,
                cache.stats().visibleSegments, rebuilt ? 1 : 0);
  out << line;
  return out.good() ? 0 : 1;
}

}  // namespace

int runBenchEdit(const std::vector<std::string>& args, std::istream& in, std::ostream& out, std::ostream& err) {
  try {
    return benchEdit(args, in, out, err);
  } catch (const std::exception& e) {
    err << "bench edit: internal error: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace continuum::app
