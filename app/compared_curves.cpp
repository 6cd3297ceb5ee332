#include "app/compared_curves.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <set>

#include "app/overlay_scene.hpp"
#include "app/scene_builder.hpp"
#include "core/edit.hpp"
#include "render/scene.hpp"

namespace continuum::app {

namespace {

std::uint8_t channel(float v) {
  return static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f));
}

render::Rgb toRgb(render::Rgba c) {
  return render::Rgb{channel(c.r), channel(c.g), channel(c.b)};
}

bool sameBits(double a, double b) {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

/// The same knot positions, `closed` and settings (the parameterization aside).
bool sameData(const core::Curve& a, const core::Curve& b) {
  if (a.closed != b.closed || a.knots.size() != b.knots.size()) return false;
  for (std::size_t i = 0; i < a.knots.size(); ++i)
    if (!sameBits(a.knots[i].p.x, b.knots[i].p.x) || !sameBits(a.knots[i].p.y, b.knots[i].p.y)) return false;
  core::InterpolationSettings x = a.interpolation, y = b.interpolation;
  x.parameterization = y.parameterization;
  return x == y;
}

const char* parameterizationWord(core::Parameterization p) {
  switch (p) {
    case core::Parameterization::Uniform:
      return "uniform";
    case core::Parameterization::Chordal:
      return "chordal";
    case core::Parameterization::Centripetal:
      return "centripetal";
    case core::Parameterization::Foley:
      return "Foley";
    case core::Parameterization::Affine:
      return "affine";
  }
  return "";
}

const char* endWord(core::EndCondition e) {
  switch (e) {
    case core::EndCondition::Natural:
      return "natural";
    case core::EndCondition::Bessel:
      return "Bessel";
    case core::EndCondition::Clamped:
      return "clamped";
    case core::EndCondition::NotAKnot:
      return "not-a-knot";
    case core::EndCondition::Quadratic:
      return "quadratic";
  }
  return "";
}

/// "natural ends", "natural/Bessel ends", "closed".
std::string endsOf(const core::Curve& c) {
  if (c.closed) return "closed";
  std::string text = endWord(c.interpolation.end[0]);
  if (c.interpolation.end[1] != c.interpolation.end[0]) {
    text += '/';
    text += endWord(c.interpolation.end[1]);
  }
  text += " ends";
  return text;
}

/// The names of `curves` (each with its place in the document, from 1), as the header says.
std::vector<std::string> namesOf(const std::vector<std::pair<const core::Curve*, int>>& curves) {
  std::set<std::string> parameterizations, ends;
  for (const auto& [c, place] : curves) {
    if (c->kind != core::CurveKind::Interpolate) continue;
    parameterizations.insert(parameterizationWord(c->interpolation.parameterization));
    ends.insert(endsOf(*c));
  }
  std::vector<std::string> names;
  for (const auto& [c, place] : curves) {
    std::string name;
    if (c->kind == core::CurveKind::Interpolate) {
      if (parameterizations.size() > 1) name = parameterizationWord(c->interpolation.parameterization);
      if (ends.size() > 1) {
        if (!name.empty()) name += ", ";
        name += endsOf(*c);
      }
    }
    if (name.empty()) {
      name = "curve ";
      name += std::to_string(place);
    }
    names.push_back(std::move(name));
  }
  // Two alike: each with its place too.
  for (std::size_t i = 0; i < names.size(); ++i) {
    bool alike = false;
    for (std::size_t j = 0; j < names.size(); ++j) alike |= j != i && names[j] == names[i];
    if (alike && names[i].rfind("curve ", 0) != 0) {
      names[i] += " (curve ";
      names[i] += std::to_string(curves[i].second);
      names[i] += ')';
    }
  }
  return names;
}

}  // namespace

render::Rgb curveColour(const std::string& hex) {
  return toRgb(render::parseHexColour(hex.c_str()));
}

void ComparedCurves::update(const core::Document& doc, std::int64_t followed, int widthPx) {
  // The curves, the followed one first: (curve, place in the document, colour, key).
  struct Entry {
    const core::Curve* curve;
    int place;
    render::Rgb colour;
    std::pair<std::int64_t, int> key;
  };
  std::vector<Entry> entries;
  const core::Curve* followedCurve = nullptr;
  for (std::size_t i = 0; i < doc.curves.size(); ++i) {
    const core::Curve& c = doc.curves[i];
    if (c.id == followed) {
      followedCurve = &c;
      entries.insert(entries.begin(), {&c, static_cast<int>(i) + 1, curveColour(c.style.color), {c.id, -1}});
    } else if (app::segmentCount(c) > 0 && entries.size() < kMaxComparedCurves + (followedCurve ? 1 : 0)) {
      entries.push_back({&c, static_cast<int>(i) + 1, curveColour(c.style.color), {c.id, -1}});
    }
  }
  others_.clear();
  name_.clear();
  if (!followedCurve) {
    series_.clear();
    return;
  }
  // The parameterizations overlay's curves, as the canvas draws them.
  const core::OverlaySettings& o = doc.overlays;
  const core::Curve* overlayCurve = nullptr;
  if (o.parameterizations && o.curve)
    for (const core::Curve& c : doc.curves)
      if (c.id == *o.curve && c.kind == core::CurveKind::Interpolate && app::segmentCount(c) > 0) overlayCurve = &c;
  if (overlayCurve) {
    const int place = static_cast<int>(overlayCurve - doc.curves.data()) + 1;
    // The canvas's own alternatives (one cache: derived once while the knots hold still).
    for (const AlternativeCurve& alternative : alternativeCurves(*overlayCurve)) {
      const OtherParameterization& a = alternative.other;
      if (entries.size() >= kMaxComparedCurves + 1) break;
      if (!o.parameterizationShown[static_cast<std::size_t>(a.parameterization)]) continue;
      bool stored = false;  // Drawn already as a curve of the document.
      for (const core::Curve& c : doc.curves)
        stored |= c.id != overlayCurve->id && c.kind == core::CurveKind::Interpolate &&
                  c.interpolation.parameterization == a.parameterization && sameData(c, a.curve);
      if (stored) continue;
      const int p = static_cast<int>(a.parameterization);
      entries.push_back({&a.curve, place, toRgb(overlay_colours::kParameterization[p]), {a.curve.id, p}});
    }
  }
  std::vector<std::pair<const core::Curve*, int>> named;
  for (const Entry& e : entries) named.emplace_back(e.curve, e.place);
  const std::vector<std::string> names = namesOf(named);
  name_ = names.front();
  // The series: kept for the curves still plotted, made for new ones, dropped for the rest.
  std::map<std::pair<std::int64_t, int>, std::unique_ptr<PlotSeries>> kept;
  for (std::size_t i = 1; i < entries.size(); ++i) {
    const Entry& e = entries[i];
    auto it = series_.find(e.key);
    std::unique_ptr<PlotSeries> series =
        it != series_.end() ? std::move(it->second) : std::make_unique<PlotSeries>(/*classifyJoints=*/false);
    series->update(*e.curve, widthPx);
    others_.push_back({series.get(), e.colour, names[i]});
    kept[e.key] = std::move(series);
  }
  series_ = std::move(kept);
}

}  // namespace continuum::app
