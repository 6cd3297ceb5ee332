#include "core/io/document_io.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>
#include <type_traits>
#include <unordered_map>
#include <variant>

#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>

#include "core/continuity.hpp"
#include "core/edit.hpp"
#include "core/excerpt.hpp"
#include "core/io/file.hpp"
#include "core/io/fit_io.hpp"
#include "core/io/json_util.hpp"
#include "core/tolerances.hpp"

namespace continuum::core {

using nlohmann::json;
using namespace io_detail;

namespace {

constexpr const char* kFormatName = "continuum-document";
/// Comb teeth intervals per segment: at least one; the cap keeps a typo from asking for millions of teeth.
constexpr std::int64_t kMaxCombDensity = 4096;

std::string curveWhere(std::int64_t id) {
  return "curve " + std::to_string(id);
}
std::string knotWhere(std::int64_t curveId, std::size_t index) {
  return curveWhere(curveId) + ", knot " + std::to_string(index);
}

// ---------------------------------------------------------------------------------------------------------
// Semantic validation of a Document value: the rules of FORMAT.md that do not depend on JSON. Shared by the
// reader (after the structure is read) and the writer (so nothing is written that the reader would refuse).

/// A name for a message: a string, or a callable returning one, called only when a message is needed (a
/// document of 10^4 knots would otherwise build ~10^5 strings to accept it).
template <class Name>
std::string nameOf(const Name& name) {
  if constexpr (std::is_invocable_v<const Name&>) {
    return name();
  } else {
    return std::string(name);
  }
}

template <class Name>
void checkNumber(double x, const Name& what) {
  if (!isAcceptableNumber(x)) {
    fail(nameOf(what) + " must be finite and at most 1e15 in magnitude (got " +
         (std::isfinite(x) ? formatNumber(x) : std::string(std::isnan(x) ? "NaN" : "infinity")) + ")");
  }
}

template <class Name>
void checkVec(const Vec2& v, const Name& what) {
  checkNumber(v.x, [&] { return nameOf(what) + "[0]"; });
  checkNumber(v.y, [&] { return nameOf(what) + "[1]"; });
}

bool isColor(const std::string& s) {
  if (s.size() != 7 || s[0] != '#') return false;
  return std::all_of(s.begin() + 1, s.end(),
                     [](char c) { return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'f') || (c >= 'A' && c <= 'F'); });
}

void checkView(const WorldRect& v) {
  checkNumber(v.x0, "view: x0");
  checkNumber(v.y0, "view: y0");
  checkNumber(v.x1, "view: x1");
  checkNumber(v.y1, "view: y1");
  if (!(v.x0 < v.x1))
    fail("view: x0 must be less than x1 (got x0 = " + formatNumber(v.x0) + ", x1 = " + formatNumber(v.x1) + ")");
  if (!(v.y0 < v.y1))
    fail("view: y0 must be less than y1 (got y0 = " + formatNumber(v.y0) + ", y1 = " + formatNumber(v.y1) + ")");
}

/// Where an id is used: curve `curve` itself (knot < 0) or its knot number `knot`.
struct IdPlace {
  std::int64_t curve = 0;
  std::int64_t knot = -1;
  std::string text() const { return knot < 0 ? curveWhere(curve) : knotWhere(curve, static_cast<std::size_t>(knot)); }
};

void checkId(std::int64_t id, const IdPlace& place, std::unordered_map<std::int64_t, IdPlace>& seen) {
  if (id < 1 || id > kMaxId) fail(place.text() + ": id must be a positive integer (got " + std::to_string(id) + ")");
  const auto [it, inserted] = seen.emplace(id, place);
  if (!inserted) fail(place.text() + ": id " + std::to_string(id) + " is already used by " + it->second.text());
}

void checkCurve(const Curve& c, std::unordered_map<std::int64_t, IdPlace>& seen) {
  const std::string where = curveWhere(c.id);
  checkId(c.id, IdPlace{c.id, -1}, seen);
  const std::size_t minKnots = c.closed ? 3 : 2;
  if (c.knots.size() < minKnots) {
    fail(where + ": " + (c.closed ? "a closed" : "an open") + " curve needs at least " + std::to_string(minKnots) +
         " knots (has " + std::to_string(c.knots.size()) + ")");
  }
  for (std::size_t i = 0; i < c.knots.size(); ++i) {
    const Knot& k = c.knots[i];
    const auto kw = [&] { return knotWhere(c.id, i); };
    checkId(k.id, IdPlace{c.id, static_cast<std::int64_t>(i)}, seen);
    checkVec(k.p, [&] { return kw() + ": p"; });
    checkVec(k.in, [&] { return kw() + ": in"; });
    checkVec(k.out, [&] { return kw() + ": out"; });
    checkNumber(k.t, [&] { return kw() + ": t"; });
    if (i > 0 && !(k.t > c.knots[i - 1].t)) {
      fail(kw() + ": t does not increase (" + formatNumber(k.t) + " after " + formatNumber(c.knots[i - 1].t) + ")");
    }
  }
  checkNumber(c.tClose, where + ": t_close");
  if (c.closed && !(c.tClose > c.knots.back().t)) {
    fail(where + ": t_close " + formatNumber(c.tClose) + " must be greater than the last knot's t (" +
         formatNumber(c.knots.back().t) + ")");
  }
  if (c.interpolation.startTangent) checkVec(*c.interpolation.startTangent, where + ": start_tangent");
  if (c.interpolation.endTangent) checkVec(*c.interpolation.endTangent, where + ": end_tangent");
  if (c.comb.scale) {
    checkNumber(*c.comb.scale, where + ": comb scale");
    if (!(*c.comb.scale > 0.0))
      fail(where + ": comb scale must be \"auto\" or positive (got " + formatNumber(*c.comb.scale) + ")");
  }
  if (c.comb.density < 1 || c.comb.density > kMaxCombDensity) {
    fail(where + ": comb density must be between 1 and " + std::to_string(kMaxCombDensity) + " (got " +
         std::to_string(c.comb.density) + ")");
  }
  checkNumber(c.style.width, where + ": style width");
  if (!(c.style.width > 0.0)) fail(where + ": style width must be positive (got " + formatNumber(c.style.width) + ")");
  if (!isColor(c.style.color))
    fail(where + ": style color must be \"#rrggbb\" (got \"" + excerpt(c.style.color) + "\")");
}

/// The code point of the UTF-8 sequence at text[i], advancing i past it; none (i unchanged) when the bytes
/// there are not well-formed UTF-8 (overlong forms, surrogates and values beyond U+10FFFF included).
std::optional<char32_t> decodeUtf8(std::string_view text, std::size_t& i) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
  const unsigned char lead = byte(i);
  if (lead < 0x80) {
    ++i;
    return char32_t{lead};
  }
  const std::size_t length = lead >= 0xF0 ? 4 : lead >= 0xE0 ? 3 : lead >= 0xC0 ? 2 : 0;
  if (length == 0 || lead > 0xF4 || i + length > text.size()) return std::nullopt;
  char32_t c = lead & (0x7F >> length);
  for (std::size_t k = 1; k < length; ++k) {
    if ((byte(i + k) & 0xC0) != 0x80) return std::nullopt;
    c = (c << 6) | (byte(i + k) & 0x3F);
  }
  constexpr char32_t kSmallest[] = {0, 0, 0x80, 0x800, 0x10000};
  if (c < kSmallest[length] || c > 0x10FFFF || (c >= 0xD800 && c <= 0xDFFF)) return std::nullopt;
  i += length;
  return c;
}

/// Characters a one-line caption may not hold: C0 and C1 controls, DEL, and the Unicode line and paragraph
/// separators.
bool breaksTheLine(char32_t c) {
  return c < 0x20 || (c >= 0x7F && c <= 0x9F) || c == 0x2028 || c == 0x2029;
}

/// A caption is refused, not cut, so that opening and saving a document never changes it behind the user's
/// back, and the writer refuses what the reader would.
void checkCaption(const std::string& caption) {
  if (caption.size() > kMaxCaptionBytes) {
    fail("caption must be at most " + std::to_string(kMaxCaptionBytes) + " bytes (got \"" + excerpt(caption) + "\")");
  }
  for (std::size_t i = 0; i < caption.size();) {
    const std::size_t at = i;
    const std::optional<char32_t> c = decodeUtf8(caption, i);
    if (!c) fail("caption is not valid UTF-8 at byte " + std::to_string(at));
    if (breaksTheLine(*c)) {
      fail("caption must be one line without control characters (got \"" + excerpt(caption) + "\")");
    }
  }
}

/// An overlay id, when set, is a valid id; one that names nothing is not an error (the overlay draws nothing).
void checkOverlayId(const std::optional<std::int64_t>& id, const char* field) {
  if (id && (*id < 1 || *id > kMaxId)) {
    fail(std::string("overlays: ") + field + " must be a positive integer id (got " + std::to_string(*id) + ")");
  }
}

void checkOverlayScale(const std::optional<double>& scale, const char* field) {
  if (!scale) return;
  checkNumber(*scale, std::string("overlays: ") + field);
  if (!(*scale > 0.0))
    fail(std::string("overlays: ") + field + " must be \"auto\" or positive (got " + formatNumber(*scale) + ")");
}

void checkOverlays(const OverlaySettings& o) {
  checkOverlayId(o.curve, "curve");
  checkOverlayId(o.construction, "construction");
  checkNumber(o.t, "overlays: t");
  checkOverlayScale(o.velocityScale, "velocity_scale");
  checkOverlayScale(o.accelerationScale, "acceleration_scale");
}

void checkDocument(const Document& d) {
  checkView(d.view);
  checkCaption(d.caption);
  checkOverlays(d.overlays);
  std::unordered_map<std::int64_t, IdPlace> seen;  // id -> where it was first used
  seen.reserve(d.curves.size() + std::accumulate(d.curves.begin(), d.curves.end(), std::size_t{0},
                                                 [](std::size_t n, const Curve& c) { return n + c.knots.size(); }));
  for (const Curve& c : d.curves) checkCurve(c, seen);
}

// ---------------------------------------------------------------------------------------------------------
// Reading the JSON structure of a document.

const json& requireObject(const json& value, const std::string& what) {
  if (!value.is_object()) fail(what + " must be an object (got " + describe(value) + ")");
  return value;
}

const json& requireArray(const json& value, const std::string& what) {
  if (!value.is_array()) fail(what + " must be an array (got " + describe(value) + ")");
  return value;
}

Vec2 readVec2(const json& value, const std::string& what) {
  if (!value.is_array() || value.size() != 2) fail(what + " must be a point [x, y] (got " + describe(value) + ")");
  return Vec2{readNumber(value[0], what + "[0]"), readNumber(value[1], what + "[1]")};
}

std::optional<Vec2> readOptionalVec2(const json& object, const char* key, const std::string& where) {
  const json* v = member(object, key);
  if (v == nullptr || v->is_null()) return std::nullopt;
  return readVec2(*v, where + ": " + key);
}

std::int64_t readId(const json& value, const std::string& where) {
  const bool integral =
      value.is_number() && std::isfinite(value.get<double>()) && value.get<double>() == std::floor(value.get<double>());
  if (!integral || value.get<double>() < 1.0 || value.get<double>() > static_cast<double>(kMaxId)) {
    fail(where + ": id must be a positive integer (got " + describe(value) + ")");
  }
  return readInteger(value, where + ": id", 1, kMaxId);
}

constexpr const char* kExpectedModes = "c0, g1, c1, g2 or c2";
constexpr const char* kExpectedKinds = "handles or interpolate";
constexpr const char* kExpectedParameterizations = "uniform, chordal, centripetal, foley or affine";
constexpr const char* kExpectedEnds = "natural, bessel, clamped, not-a-knot or quadratic";

KnotMode readMode(const json& value, const std::string& where) {
  const std::string s = readString(value, where + ": mode");
  const auto m = parseKnotMode(s);
  if (!m) fail(where + ": unknown mode \"" + excerpt(s) + "\" (expected " + kExpectedModes + ")");
  return *m;
}

Parameterization readParameterization(const json& value, const std::string& what) {
  const std::string s = readString(value, what);
  const auto p = parseParameterization(s);
  if (!p)
    fail(what + ": unknown parameterization \"" + excerpt(s) + "\" (expected " + kExpectedParameterizations + ")");
  return *p;
}

EndCondition readEndCondition(const json& value, const std::string& what) {
  const std::string s = readString(value, what);
  const auto e = parseEndCondition(s);
  if (!e) fail(what + ": unknown end condition \"" + excerpt(s) + "\" (expected " + kExpectedEnds + ")");
  return *e;
}

/// `end`: one name for both ends, or [start, end].
void readEnds(const json& value, const std::string& what, EndCondition (&end)[2]) {
  if (value.is_string()) {
    end[0] = end[1] = readEndCondition(value, what);
  } else if (value.is_array() && value.size() == 2) {
    end[0] = readEndCondition(value[0], what + "[0]");
    end[1] = readEndCondition(value[1], what + "[1]");
  } else {
    fail(what + " must be an end condition or a pair of them (got " + describe(value) + ")");
  }
}

InterpolationSettings readInterpolation(const json& value, const std::string& where) {
  InterpolationSettings s;
  requireObject(value, where + ": interpolation");
  if (const json* p = member(value, "parameterization")) {
    s.parameterization = readParameterization(*p, where + ": interpolation parameterization");
  }
  if (const json* e = member(value, "end")) readEnds(*e, where + ": interpolation end", s.end);
  s.startTangent = readOptionalVec2(value, "start_tangent", where + ": interpolation");
  s.endTangent = readOptionalVec2(value, "end_tangent", where + ": interpolation");
  return s;
}

CombSettings readComb(const json& value, const std::string& where) {
  CombSettings c;
  requireObject(value, where + ": comb");
  if (const json* on = member(value, "on")) c.on = readBool(*on, where + ": comb on");
  if (const json* scale = member(value, "scale")) {
    if (scale->is_string()) {
      if (scale->get<std::string>() != "auto") {
        fail(where + ": comb scale must be \"auto\" or a number (got " + describe(*scale) + ")");
      }
      c.scale = std::nullopt;
    } else {
      c.scale = readNumber(*scale, where + ": comb scale");
    }
  }
  if (const json* density = member(value, "density")) {
    c.density = static_cast<int>(readInteger(*density, where + ": comb density", 1, kMaxCombDensity));
  }
  return c;
}

CurveStyle readStyle(const json& value, const std::string& where) {
  CurveStyle s;
  requireObject(value, where + ": style");
  if (const json* w = member(value, "width")) s.width = readNumber(*w, where + ": style width");
  if (const json* c = member(value, "color")) s.color = readString(*c, where + ": style color");
  return s;
}

Knot readKnot(const json& value, CurveKind kind, const std::string& where) {
  requireObject(value, where);
  Knot k;
  k.id = readId(required(value, "id", where), where);
  k.p = readVec2(required(value, "p", where), where + ": p");
  k.t = readNumber(required(value, "t", where), where + ": t");
  if (kind == CurveKind::Handles) {
    k.in = readVec2(required(value, "in", where), where + ": in");
    k.out = readVec2(required(value, "out", where), where + ": out");
    k.mode = readMode(required(value, "mode", where), where);
  } else {
    // An interpolating curve derives its handles from the knots (the solver arrives with a later issue and
    // then overwrites these); stored handles are read when present, otherwise they start on the knot.
    const json* in = member(value, "in");
    const json* out = member(value, "out");
    k.in = in != nullptr ? readVec2(*in, where + ": in") : k.p;
    k.out = out != nullptr ? readVec2(*out, where + ": out") : k.p;
    // Every interior knot of an interpolating C² spline is C², which is the default here.
    const json* mode = member(value, "mode");
    k.mode = mode != nullptr ? readMode(*mode, where) : KnotMode::C2;
  }
  return k;
}

Curve readCurve(const json& value, std::size_t index) {
  const std::string at = "curve at index " + std::to_string(index);
  requireObject(value, at);
  Curve c;
  c.id = readId(required(value, "id", at), at);
  const std::string where = curveWhere(c.id);
  const std::string kind = readString(required(value, "kind", where), where + ": kind");
  const auto parsedKind = parseCurveKind(kind);
  if (!parsedKind) fail(where + ": unknown kind \"" + excerpt(kind) + "\" (expected " + kExpectedKinds + ")");
  c.kind = *parsedKind;
  if (const json* closed = member(value, "closed")) c.closed = readBool(*closed, where + ": closed");
  const json& knots = requireArray(required(value, "knots", where), where + ": knots");
  c.knots.reserve(knots.size());
  for (std::size_t i = 0; i < knots.size(); ++i) c.knots.push_back(readKnot(knots[i], c.kind, knotWhere(c.id, i)));
  // t_close is required when closed; an open curve may keep the value it had when it was last closed.
  if (const json* tClose = member(value, "t_close")) {
    c.tClose = readNumber(*tClose, where + ": t_close");
  } else if (c.closed) {
    fail(where + ": a closed curve needs t_close (the parameter at which knot 0 is reached again)");
  }
  if (const json* s = member(value, "interpolation")) c.interpolation = readInterpolation(*s, where);
  if (const json* s = member(value, "comb")) c.comb = readComb(*s, where);
  if (const json* s = member(value, "style")) c.style = readStyle(*s, where);
  return c;
}

/// An overlay's curve or knot id: absent or null is none.
std::optional<std::int64_t> readOverlayId(const json& object, const char* key) {
  const json* v = member(object, key);
  if (v == nullptr || v->is_null()) return std::nullopt;
  const std::string what = std::string("overlays: ") + key;
  if (!v->is_number() || !std::isfinite(v->get<double>()) || v->get<double>() != std::floor(v->get<double>()) ||
      v->get<double>() < 1.0 || v->get<double>() > static_cast<double>(kMaxId)) {
    fail(what + " must be a positive integer id (got " + describe(*v) + ")");
  }
  return readInteger(*v, what, 1, kMaxId);
}

/// An arrow scale: "auto" (none) or a positive number.
std::optional<double> readOverlayScale(const json& object, const char* key) {
  const json* v = member(object, key);
  if (v == nullptr) return std::nullopt;
  const std::string what = std::string("overlays: ") + key;
  if (v->is_string()) {
    if (v->get<std::string>() != "auto") fail(what + " must be \"auto\" or a number (got " + describe(*v) + ")");
    return std::nullopt;
  }
  const double x = readNumber(*v, what);
  if (!(x > 0.0)) fail(what + " must be \"auto\" or positive (got " + describe(*v) + ")");
  return x;
}

/// `parameterizations`: true or false (every one shown), or a list of names: on, with those shown.
void readParameterizations(const json& value, OverlaySettings& o) {
  const std::string what = "overlays: parameterizations";
  if (value.is_boolean()) {
    o.parameterizations = value.get<bool>();
    return;
  }
  if (!value.is_array()) fail(what + " must be true, false or a list of names (got " + describe(value) + ")");
  o.parameterizations = true;
  o.parameterizationShown.fill(false);
  for (const json& item : value) {
    if (!item.is_string()) fail(what + ": a name must be a string (got " + describe(item) + ")");
    const std::string s = item.get<std::string>();
    const auto p = parseParameterization(s);
    if (!p)
      fail(what + ": unknown parameterization \"" + excerpt(s) + "\" (expected " + kExpectedParameterizations + ")");
    bool& shown = o.parameterizationShown[static_cast<std::size_t>(*p)];
    if (shown) fail(what + ": \"" + excerpt(s) + "\" is listed twice");
    shown = true;
  }
}

OverlaySettings readOverlays(const json& value) {
  requireObject(value, "overlays");
  OverlaySettings o;
  const auto flag = [&](const json& object, const char* key, const std::string& where, bool& out) {
    if (const json* v = member(object, key)) out = readBool(*v, where + key);
  };
  o.curve = readOverlayId(value, "curve");
  if (const json* t = member(value, "t")) o.t = readNumber(*t, "overlays: t");
  flag(value, "particle", "overlays: ", o.particle);
  flag(value, "decasteljau", "overlays: ", o.decasteljau);
  flag(value, "hodograph", "overlays: ", o.hodograph);
  o.construction = readOverlayId(value, "construction");
  if (const json* v = member(value, "parameterizations")) readParameterizations(*v, o);
  flag(value, "parameterization_combs", "overlays: ", o.parameterizationCombs);
  flag(value, "influence", "overlays: ", o.influence);
  if (const json* plots = member(value, "plots")) {
    requireObject(*plots, "overlays: plots");
    flag(*plots, "speed", "overlays: plots ", o.plots.speed);
    flag(*plots, "curvature", "overlays: plots ", o.plots.curvature);
    flag(*plots, "arc_length", "overlays: plots ", o.plots.arcLength);
  }
  o.velocityScale = readOverlayScale(value, "velocity_scale");
  o.accelerationScale = readOverlayScale(value, "acceleration_scale");
  return o;
}

WorldRect readView(const json& value) {
  requireObject(value, "view");
  WorldRect v;
  v.x0 = readNumber(required(value, "x0", "view"), "view: x0");
  v.y0 = readNumber(required(value, "y0", "view"), "view: y0");
  v.x1 = readNumber(required(value, "x1", "view"), "view: x1");
  v.y1 = readNumber(required(value, "y1", "view"), "view: y1");
  return v;
}

Document readDocument(const json& root) {
  if (!root.is_object()) fail("a document must be a JSON object (got " + describe(root) + ")");
  const json& format = required(root, "format", "document");
  if (!format.is_string() || format.get<std::string>() != kFormatName) {
    fail("not a Continuum document: format is " + describe(format) + ", expected \"" + kFormatName + "\"");
  }
  const json& versionJson = required(root, "version", "document");
  const std::int64_t version = readInteger(versionJson, "version", -kMaxId, kMaxId);
  if (version > kDocumentVersion) {
    fail("document version " + std::to_string(version) + " is newer than this program's version " +
         std::to_string(kDocumentVersion));
  }
  if (version < 1) fail("document version " + std::to_string(version) + " is not valid (versions start at 1)");

  Document d;
  if (const json* view = member(root, "view")) d.view = readView(*view);
  if (const json* caption = member(root, "caption")) d.caption = readString(*caption, "caption");
  if (const json* overlays = member(root, "overlays")) d.overlays = readOverlays(*overlays);
  const json& curves = requireArray(required(root, "curves", "document"), "curves");
  d.curves.reserve(curves.size());
  for (std::size_t i = 0; i < curves.size(); ++i) d.curves.push_back(readCurve(curves[i], i));
  checkDocument(d);
  return d;
}

// ---------------------------------------------------------------------------------------------------------
// Writing.

std::string vec(const Vec2& v) {
  // Appended piece by piece: GCC 12 reports a false -Wrestrict on "[" + std::string temporaries.
  std::string s(1, '[');
  s += formatNumber(v.x);
  s += ", ";
  s += formatNumber(v.y);
  s += ']';
  return s;
}
std::string optionalVec(const std::optional<Vec2>& v) {
  return v ? vec(*v) : "null";
}

std::string boolean(bool b) {
  return b ? "true" : "false";
}
std::string scaleText(const std::optional<double>& s) {
  return s ? formatNumber(*s) : std::string("\"auto\"");
}

/// true or false, or while on with some hidden the list of those shown (in core::Parameterization's order).
std::string parameterizationsText(const OverlaySettings& o) {
  const bool all =
      std::all_of(o.parameterizationShown.begin(), o.parameterizationShown.end(), [](bool b) { return b; });
  if (!o.parameterizations || all) return boolean(o.parameterizations);
  std::string out(1, '[');
  for (std::size_t p = 0; p < o.parameterizationShown.size(); ++p) {
    if (!o.parameterizationShown[p]) continue;
    if (out.size() > 1) out += ", ";
    out += quote(name(static_cast<Parameterization>(p)));
  }
  out += ']';
  return out;
}

/// The overlays on one line, every field written (ids only when set, parameterization_combs only when on); nothing when
/// they are the defaults.
std::string writeOverlays(const OverlaySettings& o) {
  if (o == OverlaySettings{}) return {};
  std::string out = " \"overlays\": {";
  if (o.curve) out += "\"curve\": " + std::to_string(*o.curve) + ", ";
  out += "\"t\": " + formatNumber(o.t) + ", \"particle\": " + boolean(o.particle) +
         ", \"decasteljau\": " + boolean(o.decasteljau) + ", \"hodograph\": " + boolean(o.hodograph) + ", ";
  if (o.construction) out += "\"construction\": " + std::to_string(*o.construction) + ", ";
  out += "\"parameterizations\": " + parameterizationsText(o) + ", ";
  if (o.parameterizationCombs) out += "\"parameterization_combs\": true, ";
  out += "\"influence\": " + boolean(o.influence) + ", \"plots\": {\"speed\": " + boolean(o.plots.speed) +
         ", \"curvature\": " + boolean(o.plots.curvature) + ", \"arc_length\": " + boolean(o.plots.arcLength) +
         "}, \"velocity_scale\": " + scaleText(o.velocityScale) +
         ", \"acceleration_scale\": " + scaleText(o.accelerationScale) + "},\n";
  return out;
}

std::string writeDocument(const Document& d) {
  std::string out;
  out += "{\"format\": \"" + std::string(kFormatName) + "\", \"version\": " + std::to_string(kDocumentVersion) + ",\n";
  if (!d.caption.empty()) out += " \"caption\": " + quote(d.caption) + ",\n";
  out += " \"view\": {\"x0\": " + formatNumber(d.view.x0) + ", \"y0\": " + formatNumber(d.view.y0) +
         ", \"x1\": " + formatNumber(d.view.x1) + ", \"y1\": " + formatNumber(d.view.y1) + "},\n";
  out += writeOverlays(d.overlays);
  out += " \"curves\": [";
  for (std::size_t ci = 0; ci < d.curves.size(); ++ci) {
    const Curve& c = d.curves[ci];
    out += ci == 0 ? "\n" : ",\n";
    out += "  {\"id\": " + std::to_string(c.id) + ", \"closed\": " + (c.closed ? "true" : "false") +
           ", \"kind\": " + quote(name(c.kind)) + ",\n";
    out += "   \"knots\": [";
    for (std::size_t ki = 0; ki < c.knots.size(); ++ki) {
      const Knot& k = c.knots[ki];
      out += ki == 0 ? "\n" : ",\n";
      out += "    {\"id\": " + std::to_string(k.id) + ", \"p\": " + vec(k.p) + ", \"in\": " + vec(k.in) +
             ", \"out\": " + vec(k.out) + ", \"t\": " + formatNumber(k.t) + ", \"mode\": " + quote(name(k.mode)) + "}";
    }
    out += c.knots.empty() ? "],\n" : "\n   ],\n";
    // An open curve keeps a t_close it had when it was closed (so a document reads back equal).
    if (c.closed || c.tClose != 0.0 || std::signbit(c.tClose))
      out += "   \"t_close\": " + formatNumber(c.tClose) + ",\n";
    const InterpolationSettings& s = c.interpolation;
    out += "   \"interpolation\": {\"parameterization\": " + quote(name(s.parameterization)) + ", \"end\": [" +
           quote(name(s.end[0])) + ", " + quote(name(s.end[1])) +
           "], \"start_tangent\": " + optionalVec(s.startTangent) + ", \"end_tangent\": " + optionalVec(s.endTangent) +
           "},\n";
    out += "   \"comb\": {\"on\": " + std::string(c.comb.on ? "true" : "false") +
           ", \"scale\": " + (c.comb.scale ? formatNumber(*c.comb.scale) : std::string("\"auto\"")) +
           ", \"density\": " + std::to_string(c.comb.density) + "},\n";
    out += "   \"style\": {\"width\": " + formatNumber(c.style.width) + ", \"color\": " + quote(c.style.color) + "}}";
  }
  out += d.curves.empty() ? "]}\n" : "\n ]}\n";
  return out;
}

// ---------------------------------------------------------------------------------------------------------
// Other inputs opened as documents.

InputKind kindOf(const json& root) {
  if (!root.is_object()) return InputKind::Unknown;
  if (const json* f = member(root, "format"); f != nullptr && f->is_string() && f->get<std::string>() == kFormatName) {
    return InputKind::Document;
  }
  if (member(root, "points") != nullptr) return InputKind::FitInput;
  if (member(root, "control_points") != nullptr || member(root, "segments") != nullptr) return InputKind::Spline;
  return InputKind::Unknown;
}

/// The bounding box of every knot and handle framed by withViewMargin.
WorldRect viewAround(const Document& d) {
  Box<2> box;
  for (const Curve& c : d.curves) {
    for (const Knot& k : c.knots) {
      box.add(k.p);
      box.add(k.in);
      box.add(k.out);
    }
  }
  if (box.empty()) return WorldRect{};
  const Box<2> framed = withViewMargin(box);
  return WorldRect{framed.lo.x, framed.lo.y, framed.hi.x, framed.hi.y};
}

/// A fit input (FORMAT.md `fit`) as one `interpolate` curve through the points, with the settings of the file
/// and the handles of the C² interpolating spline (the same solve as `continuum fit`, same errors).
Document fitInputAsDocument(const Result<FitInput>& input) {
  if (!input) fail(input.error().message);
  if (input->dimension() != 2) fail("a 3D fit input cannot be opened as a document (documents are 2D)");
  FitSettings settings;
  if (input->parameterization) settings.parameterization = *input->parameterization;
  for (int e = 0; e < 2; ++e)
    if (input->end[e]) settings.end[e] = *input->end[e];
  if (input->closed) settings.closed = *input->closed;
  settings.knots = input->knots;
  auto fitted = fit(*input, settings);
  if (!fitted) fail(fitted.error().message);
  const CubicSpline<2>& spline = std::get<0>(*fitted);

  Curve c;
  c.kind = CurveKind::Interpolate;
  c.closed = settings.closed;
  InterpolationSettings& s = c.interpolation;
  s.parameterization = settings.parameterization;
  s.end[0] = settings.end[0];
  s.end[1] = settings.end[1];
  auto tangent = [](const std::optional<std::vector<double>>& t) -> std::optional<Vec2> {
    if (!t || t->size() != 2) return std::nullopt;
    return Vec2((*t)[0], (*t)[1]);
  };
  if (!c.closed && s.end[0] == EndCondition::Clamped) s.startTangent = tangent(input->startTangent);
  if (!c.closed && s.end[1] == EndCondition::Clamped) s.endTangent = tangent(input->endTangent);
  std::int64_t nextId = 1;
  c.id = nextId++;
  const auto& pts = std::get<0>(input->points);
  const int n = static_cast<int>(pts.size()), segments = spline.segmentCount();
  c.knots.reserve(pts.size());
  for (int i = 0; i < n; ++i) {
    Knot k;
    k.id = nextId++;
    k.p = pts[i];
    // b_{3i+1} is the out handle, b_{3i-1} the in handle; an open curve's unused end handles sit on the knot.
    k.out = i < segments ? spline.points[3 * i + 1] : k.p;
    k.in = i > 0 ? spline.points[3 * i - 1] : (c.closed ? spline.points[3 * segments - 1] : k.p);
    k.t = spline.knots[i];
    k.mode = KnotMode::C2;
    c.knots.push_back(k);
  }
  if (c.closed) c.tClose = spline.knots.back();
  Document d;
  d.curves.push_back(std::move(c));
  d.view = viewAround(d);
  return d;
}

/// The mode of what a joint is (FORMAT.md "Other inputs").
KnotMode modeOf(const JointReport& r) {
  if (r.C == 2) return KnotMode::C2;
  if (r.G == 2) return KnotMode::G2;
  if (r.C == 1) return KnotMode::C1;
  if (r.G == 1) return KnotMode::G1;
  return KnotMode::C0;
}

struct Piece {
  Bezier2 cubic;
  double t0 = 0.0, t1 = 0.0;
};

/// Give each interior joint (and the closing joint when closed) the mode of what it measures as.
void assignModes(Curve& c) {
  const BezierSpline2 s = toSpline(c);
  for (const JointReport& r : classifyJoints(s)) {
    if (r.index >= 0 && static_cast<std::size_t>(r.index) < c.knots.size()) c.knots[r.index].mode = modeOf(r);
  }
}

/// One curve from consecutive pieces that meet. A closed curve's pieces also meet around the end.
Curve curveFromPieces(const std::vector<Piece>& pieces, bool closed, std::int64_t& nextId) {
  Curve c;
  c.id = nextId++;
  c.kind = CurveKind::Handles;
  c.closed = closed;
  const std::size_t m = pieces.size();
  c.knots.reserve(m + 1);
  auto addKnot = [&](Vec2 p, Vec2 in, Vec2 out, double t) {
    Knot k;
    k.id = nextId++;
    k.p = p;
    k.in = in;
    k.out = out;
    k.t = t;
    k.mode = KnotMode::C0;  // ends of open curves; joints get their measured mode below
    c.knots.push_back(k);
  };
  for (std::size_t i = 0; i < m; ++i) {
    const Bezier2& b = pieces[i].cubic;
    if (i == 0 && !closed) {
      addKnot(b.p[0], b.p[0], b.p[1], pieces[i].t0);
    } else {
      const Bezier2& a = pieces[i == 0 ? m - 1 : i - 1].cubic;
      // The two ends meet to kMeetRelative; the knot takes their midpoint (exactly either when they agree).
      addKnot(0.5 * (a.p[3] + b.p[0]), a.p[2], b.p[1], pieces[i].t0);
    }
  }
  if (closed) {
    c.tClose = pieces.back().t1;
  } else {
    const Bezier2& b = pieces.back().cubic;
    addKnot(b.p[3], b.p[2], b.p[3], pieces.back().t1);
  }
  assignModes(c);
  return c;
}

/// A spline (as `check` reads it) as `handles` curves: one per maximal run of pieces that meet.
Document splineAsDocument(AnySpline parsed) {
  if (std::holds_alternative<BezierSpline3>(parsed)) {
    fail("a 3D spline cannot be opened as a document (documents are 2D)");
  }
  BezierSpline2& s = std::get<BezierSpline2>(parsed);
  const std::size_t n = s.segments.size();

  Box<2> box;
  for (const Bezier2& b : s.segments) {
    for (const Vec2& q : b.p) box.add(q);
  }
  const double meet = kMeetRelative * box.extent();

  std::vector<Piece> pieces;
  pieces.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    Bezier2 b = std::move(s.segments[i]);  // s.segments is not used again.
    if (b.degree() > 3) {
      fail("segment " + std::to_string(i) + " has degree " + std::to_string(b.degree()) +
           "; documents hold cubic segments (degree ≤ 3)");
    }
    if (b.degree() < 3) b = elevateTo(b, 3);  // exact up to rounding
    pieces.push_back(Piece{std::move(b), s.knots[i], s.knots[i + 1]});
  }
  // meets[i]: piece i ends where piece i + 1 (i + 1 = n: piece 0, closed only) starts.
  std::vector<bool> meets(n, false);
  for (std::size_t i = 0; i < n; ++i) {
    if (i + 1 < n || s.closed) {
      meets[i] = glm::length(pieces[(i + 1) % n].cubic.p[0] - pieces[i].cubic.p[3]) <= meet;
    }
  }

  Document d;
  std::int64_t nextId = 1;
  const bool allMeet = std::all_of(meets.begin(), meets.end(), [](bool b) { return b; });
  if (s.closed && allMeet) {
    // A closed curve needs 3 knots: split the longest pieces in half (de Casteljau; the shape is unchanged).
    while (pieces.size() < 3) {
      const auto longest = std::max_element(pieces.begin(), pieces.end(),
                                            [](const Piece& a, const Piece& b) { return a.t1 - a.t0 < b.t1 - b.t0; });
      const auto [left, right] = split(longest->cubic, 0.5);
      const double tm = 0.5 * (longest->t0 + longest->t1);
      const Piece second{right, tm, longest->t1};
      *longest = Piece{left, longest->t0, tm};
      pieces.insert(longest + 1, second);
    }
    d.curves.push_back(curveFromPieces(pieces, true, nextId));
  } else {
    // Walk the pieces in order; when the closing joint meets, start after the first gap so that the run across
    // the end of a closed spline becomes one curve (its wrapped pieces shifted by the period).
    std::size_t start = 0;
    if (s.closed && meets[n - 1]) {
      start = static_cast<std::size_t>(std::find(meets.begin(), meets.end(), false) - meets.begin()) + 1;
    }
    const double period = s.knots.back() - s.knots.front();
    std::vector<Piece> run;
    for (std::size_t step = 0; step < n; ++step) {
      const std::size_t i = (start + step) % n;
      Piece piece = pieces[i];
      if (i < start) {
        piece.t0 += period;
        piece.t1 += period;
      }
      run.push_back(std::move(piece));
      if (!meets[i] || step + 1 == n) {
        d.curves.push_back(curveFromPieces(run, false, nextId));
        run.clear();
      }
    }
  }
  d.view = viewAround(d);
  return d;
}

template <class F>
auto guarded(F&& f) -> Result<decltype(f())> {
  try {
    return f();
  } catch (const InputError& e) {
    return Error{e.message};
  } catch (const json::exception& e) {
    return Error{std::string("malformed input: ") + e.what()};
  }
}

}  // namespace

Status validateDocument(const Document& d) {
  return guarded([&] {
    checkDocument(d);
    return Ok{};
  });
}

Result<Document> parseDocument(std::string_view text) {
  auto root = parseJson(text);
  if (!root) return root.error();
  const DismantleOnExit guard(*root);
  return guarded([&] { return readDocument(*root); });
}

Result<std::string> serializeDocument(const Document& d) {
  return guarded([&] {
    checkDocument(d);
    return writeDocument(d);
  });
}

Result<Document> loadDocument(const std::string& path) {
  auto text = readFile(path);
  if (!text) return text.error();
  auto d = parseDocument(*text);
  if (!d) return Error{path + ": " + d.error().message};
  return d;
}

Status saveDocument(const Document& d, const std::string& path) {
  auto text = serializeDocument(d);
  if (!text) return Error{"cannot save " + path + ": " + text.error().message};
  return writeFileAtomic(path, *text);
}

InputKind detectInputKind(std::string_view text) {
  auto root = parseJson(text);
  if (!root) return InputKind::Unknown;
  const DismantleOnExit guard(*root);
  return kindOf(*root);
}

namespace {

/// A document made from another kind of input: checked as a saved one would be, and marked imported.
OpenedInput imported(Document d, InputKind kind) {
  checkDocument(d);
  return OpenedInput{std::move(d), kind, true};
}

}  // namespace

Result<OpenedInput> openInput(std::string_view text) {
  auto root = parseJson(text);
  if (!root) return root.error();
  const DismantleOnExit guard(*root);
  const InputKind kind = kindOf(*root);
  return guarded([&]() -> OpenedInput {
    switch (kind) {
      case InputKind::Document: {
        // parseDocument stays a plain reader; the editor and `render` need the derived handles of every
        // `interpolate` curve (a document may omit them), so opening derives them.
        Document d = readDocument(*root);
        dismantle(*root);
        for (Curve& c : d.curves)
          if (c.kind == CurveKind::Interpolate)
            if (auto st = deriveInterpolation(c); !st) fail(st.error().message);
        return OpenedInput{std::move(d), kind, false};
      }
      case InputKind::FitInput: {
        const Result<FitInput> input = fitInputFromJson(*root);
        dismantle(*root);  // The JSON tree, the largest thing in memory here, is not needed any more.
        return imported(fitInputAsDocument(input), kind);
      }
      case InputKind::Spline: {
        auto spline = splineFromJson(*root);
        dismantle(*root);  // The JSON tree, the largest thing in memory here, is not needed any more.
        if (!spline) fail(spline.error().message);
        return imported(splineAsDocument(std::move(*spline)), kind);
      }
      case InputKind::Unknown:
        break;
    }
    fail("unknown input kind");
  });
}

Result<OpenedInput> openFile(const std::string& path) {
  auto text = readFile(path);
  if (!text) return text.error();
  auto opened = openInput(*text);
  if (!opened) return Error{path + ": " + opened.error().message};
  return opened;
}

}  // namespace continuum::core
