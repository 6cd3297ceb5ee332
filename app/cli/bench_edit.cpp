// `continuum bench edit FILE [--size WxH] [--view x0,y0,x1,y1] [--comb]` (FORMAT.md): the CPU side of one pointer
// move of a drag in the editor — the model update (the controller: `enforce`, or the incremental
// re-interpolation of an interpolate curve) plus bringing the canvas's scene up to date for the view — against
// the naive path measured in the same run: a full re-solve of the curve and a full rebuild of the scene.
#include "app/cli/bench_edit.hpp"

#include <cstdio>
#include <iostream>

#include <glm/geometric.hpp>

#include "app/cli/timing.hpp"
#include "app/cli/verbs.hpp"
#include "app/controller.hpp"
#include "app/options.hpp"
#include "app/scene_cache.hpp"
#include "core/c2_runs.hpp"
#include "core/io/document_io.hpp"

namespace continuum::app {
namespace {

constexpr const char* kBenchEditUsage =
    "usage: continuum bench edit FILE [--size WxH] [--view x0,y0,x1,y1] [--comb]\n"
    "\n"
    "Opens FILE as the editor does (a fit input becomes an interpolate curve) and times one pointer move of a\n"
    "drag of knot floor(n/2) of the first curve, alternately +-1e-3 x extent: the model update plus bringing\n"
    "the canvas's scene up to date for the view (default: the document's view on a --size canvas, default\n"
    "1200x800); and, in the same run, the naive path: a full re-solve and a full rebuild of the scene.\n"
    "  --comb   curvature combs on every curve\n"
    "Prints: edit n=<knots> median_s=<seconds> naive_s=<seconds>, then two lines of per-stage medians and\n"
    "counts (docs/cli.md).\n"
    "Exit codes: 0 success, 2 usage or input error, 1 internal failure (including a failed check).\n";

/// The full re-solve of a curve: interpolate curves are re-interpolated, handles curves get every C² run solved.
core::Status resolveFully(core::Curve& c) {
  if (c.kind == core::CurveKind::Interpolate) return core::deriveInterpolation(c);
  return core::solveC2Runs(c);
}

int benchEdit(const std::vector<std::string>& args, std::istream& in, std::ostream& out, std::ostream& err) {
  cli::Verb verb("bench edit", kBenchEditUsage, in, out, err);
  auto parsed = verb.parse(args, {"size", "view"}, {"comb"});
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
