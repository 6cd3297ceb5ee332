// Tests of document reading, validation and writing (FORMAT.md, document version 1), atomic saves, input
// detection and the import of fit inputs and splines. Expected values are worked out by hand from the inputs.
#include <gtest/gtest.h>

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <set>
#include <sstream>

#include "core/continuity.hpp"
#include "core/excerpt.hpp"
#include "core/io/document_io.hpp"
#include "core/io/file.hpp"
#include "temp_dir.hpp"

namespace continuum::core {
namespace {

namespace fs = std::filesystem;

// ---- helpers ------------------------------------------------------------------------------------------------

/// A valid document with one open curve (id 4) of three knots (ids 5, 6, 7); `knots` replaces the knot list and
/// `extra` is spliced into the curve object.
/// A document with one curve (id 4) of these knots; `curveExtra` adds fields to the curve (an open curve unless
/// it says "closed": keys may appear once) and `top` to the document.
std::string docWith(const std::string& knots, const std::string& curveExtra = "", const std::string& top = "") {
  const std::string closed = curveExtra.find("\"closed\"") == std::string::npos ? R"("closed": false, )" : "";
  return R"({"format": "continuum-document", "version": 1, )" + top +
         R"("view": {"x0": -1.5, "y0": -1, "x1": 1.5, "y1": 1},
  "curves": [{"id": 4, )" +
         closed + R"("kind": "handles", )" + curveExtra + R"("knots": [)" + knots + "]}]}";
}

const std::string kKnot0 = R"({"id": 5, "p": [0, 0], "in": [-0.5, 0], "out": [0.5, 0], "t": 0, "mode": "c1"})";
const std::string kKnot1 = R"({"id": 6, "p": [1, 1], "in": [0.5, 1], "out": [1.5, 1], "t": 2, "mode": "g1"})";
const std::string kKnot2 = R"({"id": 7, "p": [2, 0], "in": [1.5, 0], "out": [2.5, 0], "t": 3, "mode": "c0"})";
const std::string kThreeKnots = kKnot0 + ", " + kKnot1 + ", " + kKnot2;

std::string refusal(const std::string& text) {
  const auto r = parseDocument(text);
  EXPECT_FALSE(r.ok()) << "accepted: " << text;
  return r.ok() ? std::string() : r.error().message;
}

std::string replaced(std::string s, const std::string& from, const std::string& to) {
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) s.replace(at, from.size(), to);
  return s;
}

#define EXPECT_CONTAINS(haystack, needle) \
  EXPECT_NE(std::string(haystack).find(needle), std::string::npos) << "message: " << (haystack)

using continuum::test::TempDir;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void spit(const fs::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary);
  out << text;
}

// ---- reading ------------------------------------------------------------------------------------------------

TEST(DocumentIoRead, MinimalDocumentGetsDefaults) {
  const auto r = parseDocument(docWith(kKnot0 + ", " + kKnot1));
  ASSERT_TRUE(r.ok()) << r.error().message;
  const Document& d = *r;
  EXPECT_EQ(d.view, (WorldRect{-1.5, -1, 1.5, 1}));
  ASSERT_EQ(d.curves.size(), 1u);
  const Curve& c = d.curves[0];
  EXPECT_EQ(c.id, 4);
  EXPECT_FALSE(c.closed);
  EXPECT_EQ(c.kind, CurveKind::Handles);
  ASSERT_EQ(c.knots.size(), 2u);
  EXPECT_EQ(c.knots[1], (Knot{.id = 6, .p = {1, 1}, .in = {0.5, 1}, .out = {1.5, 1}, .t = 2, .mode = KnotMode::G1}));
  EXPECT_EQ(c.interpolation, InterpolationSettings{});
  EXPECT_EQ(c.comb, CombSettings{});
  EXPECT_EQ(c.style, CurveStyle{});
}

TEST(DocumentIoRead, AllFieldsAndUnknownFieldsIgnored) {
  const std::string text = docWith(kThreeKnots,
                                   R"("t_close": 4.5, "future": {"x": 1},
      "interpolation": {"parameterization": "nielson", "end": ["bessel", "not_a_knot"], "start_tangent": [1, 2],
                        "end_tangent": null},
      "comb": {"on": true, "scale": 0.25, "density": 8}, "style": {"width": 3.5, "color": "#A0b1C2"}, )",
                                   R"("generator": "someone else", )");
  const auto r = parseDocument(text);
  ASSERT_TRUE(r.ok()) << r.error().message;
  const Curve& c = r->curves[0];
  EXPECT_EQ(c.tClose, 4.5);  // kept on an open curve
  EXPECT_EQ(c.interpolation.parameterization, Parameterization::Affine);
  EXPECT_EQ(c.interpolation.end[0], EndCondition::Bessel);
  EXPECT_EQ(c.interpolation.end[1], EndCondition::NotAKnot);
  EXPECT_EQ(c.interpolation.startTangent, Vec2(1, 2));
  EXPECT_EQ(c.interpolation.endTangent, std::nullopt);
  EXPECT_TRUE(c.comb.on);
  EXPECT_EQ(c.comb.scale, 0.25);
  EXPECT_EQ(c.comb.density, 8);
  EXPECT_EQ(c.style.width, 3.5);
  EXPECT_EQ(c.style.color, "#A0b1C2");
}

TEST(DocumentIoRead, SingleEndConditionAppliesToBothEnds) {
  const auto r = parseDocument(docWith(kThreeKnots, R"("interpolation": {"end": "quadratic"}, )"));
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(r->curves[0].interpolation.end[0], EndCondition::Quadratic);
  EXPECT_EQ(r->curves[0].interpolation.end[1], EndCondition::Quadratic);
  EXPECT_EQ(r->curves[0].interpolation.parameterization, Parameterization::Chordal);
}

TEST(DocumentIoRead, InterpolateCurveMayOmitHandlesAndModes) {
  const std::string text = R"({"format": "continuum-document", "version": 1, "curves": [
    {"id": 1, "kind": "interpolate", "knots": [{"id": 2, "p": [0, 0], "t": 0}, {"id": 3, "p": [3, 4], "t": 5,
      "in": [2, 4], "mode": "g1"}]}]})";
  const auto r = parseDocument(text);
  ASSERT_TRUE(r.ok()) << r.error().message;
  const Curve& c = r->curves[0];
  EXPECT_EQ(c.kind, CurveKind::Interpolate);
  EXPECT_EQ(r->view, WorldRect{});  // view is optional
  EXPECT_EQ(c.knots[0].in, Vec2(0, 0));
  EXPECT_EQ(c.knots[0].out, Vec2(0, 0));
  EXPECT_EQ(c.knots[0].mode, KnotMode::C2);
  EXPECT_EQ(c.knots[1].in, Vec2(2, 4));
  EXPECT_EQ(c.knots[1].out, Vec2(3, 4));
  EXPECT_EQ(c.knots[1].mode, KnotMode::G1);
}

TEST(DocumentIoRead, ZeroWithAndWithoutFractionReadEqual) {
  const auto a = parseDocument(docWith(kThreeKnots));
  const auto b = parseDocument(
      docWith(replaced(replaced(kKnot0, R"("t": 0)", R"("t": 0.0)"), R"("p": [0, 0])", R"("p": [0.0, -0.0e0])") + ", " +
              kKnot1 + ", " + replaced(kKnot2, R"("t": 3)", R"("t": 3.0)")));
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_EQ(*a, *b);
}

TEST(DocumentIoRead, EmptyDocumentIsValid) {
  const auto r = parseDocument(R"({"format": "continuum-document", "version": 1, "curves": []})");
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_TRUE(r->curves.empty());
}

// ---- the caption (an extension of version 1) ----------------------------------------------------------------

TEST(DocumentIoCaption, RoundTripsWithQuotesBackslashesAndUnicode) {
  // In the file: C¹ with Δ₀ : Δ₁ = 1 : 2 — "so" \ not mirror-symmetric (JSON escapes for the quotes and the
  // backslash, \u escapes for two of the characters, the rest as UTF-8).
  const std::string inFile = R"(C\u00b9 with \u0394₀ : Δ₁ = 1 : 2 — \"so\" \\ not mirror-symmetric)";
  const std::string expected =
      "C\xC2\xB9 with \xCE\x94\xE2\x82\x80 : \xCE\x94\xE2\x82\x81 = 1 : 2 \xE2\x80\x94 "
      "\"so\" \\ not mirror-symmetric";
  const auto d = parseDocument(docWith(kThreeKnots, "", R"("caption": ")" + inFile + R"(", )"));
  ASSERT_TRUE(d.ok()) << d.error().message;
  EXPECT_EQ(d->caption, expected);
  const auto text = serializeDocument(*d);
  ASSERT_TRUE(text.ok()) << text.error().message;
  // Its own line after the version, written as UTF-8 with only the quotes and the backslash escaped.
  const std::string line =
      " \"caption\": \"C\xC2\xB9 with \xCE\x94\xE2\x82\x80 : \xCE\x94\xE2\x82\x81 = 1 : 2 "
      "\xE2\x80\x94 \\\"so\\\" \\\\ not mirror-symmetric\",\n";
  EXPECT_EQ(text->substr(0, text->find(" \"view\"")), "{\"format\": \"continuum-document\", \"version\": 1,\n" + line);
  const auto back = parseDocument(*text);
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_EQ(*back, *d);
  EXPECT_EQ(*serializeDocument(*back), *text);
}

TEST(DocumentIoCaption, AbsentOrEmptyIsNoneAndIsNotWritten) {
  for (const std::string& top : {std::string(), std::string(R"("caption": "", )")}) {
    SCOPED_TRACE(top);
    const auto d = parseDocument(docWith(kThreeKnots, "", top));
    ASSERT_TRUE(d.ok()) << d.error().message;
    EXPECT_EQ(d->caption, "");
    const auto text = serializeDocument(*d);
    ASSERT_TRUE(text.ok()) << text.error().message;
    EXPECT_EQ(text->find("caption"), std::string::npos) << *text;
  }
}

TEST(DocumentIoCaption, IsPartOfTheDocumentsValue) {
  const auto a = parseDocument(docWith(kThreeKnots, "", R"("caption": "a", )"));
  const auto b = parseDocument(docWith(kThreeKnots, "", R"("caption": "b", )"));
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_NE(*a, *b);
  Document c = *b;
  c.caption = "a";
  EXPECT_EQ(*a, c);
}

TEST(DocumentIoCaption, WrongTypeIsRefusedByName) {
  const std::pair<std::string, std::string> cases[] = {{"3", "3"},
                                                       {"null", "null"},
                                                       {"true", "true"},
                                                       {R"(["a"])", "an array of 1 item"},
                                                       {R"({"text": "a"})", "an object"}};
  for (const auto& [value, shown] : cases) {
    EXPECT_EQ(refusal(docWith(kThreeKnots, "", R"("caption": )" + value + ", ")),
              "caption must be a string (got " + shown + ")");
  }
}

TEST(DocumentIoCaption, ControlCharactersAndLineBreaksAreRefused) {
  // \n, \t, \r, NUL, DEL, U+0085 (a C1 control, "next line"), U+2028 and U+2029 (line and paragraph separators).
  for (const std::string bad : {R"(a\nb)", R"(a\tb)", R"(a\rb)", R"(a\u0000b)",
                                "a\x7F"
                                "b",
                                R"(a\u0085b)", R"(a\u2028b)", R"(a\u2029b)"}) {
    SCOPED_TRACE(bad);
    EXPECT_CONTAINS(refusal(docWith(kThreeKnots, "", R"("caption": ")" + bad + R"(", )")),
                    "caption must be one line without control characters (got \"a");
  }
  EXPECT_EQ(refusal(docWith(kThreeKnots, "", R"("caption": "two\nlines", )")),
            R"(caption must be one line without control characters (got "two\nlines"))");
}

TEST(DocumentIoCaption, AtMost500Bytes) {
  ASSERT_EQ(kMaxCaptionBytes, 500u);
  std::string twoByte;  // 250 times "é": 500 bytes, 250 characters
  for (int i = 0; i < 250; ++i) twoByte += "\xC3\xA9";
  for (const std::string& ok : {std::string(500, 'x'), twoByte}) {
    const auto d = parseDocument(docWith(kThreeKnots, "", R"("caption": ")" + ok + R"(", )"));
    ASSERT_TRUE(d.ok()) << d.error().message;
    EXPECT_EQ(d->caption, ok);
  }
  const std::string message = refusal(docWith(kThreeKnots, "", R"("caption": ")" + std::string(501, 'x') + R"(", )"));
  EXPECT_CONTAINS(message, "caption must be at most 500 bytes");
  EXPECT_CONTAINS(message, "(501 bytes)");
  EXPECT_LT(message.size(), 120u);
}

TEST(DocumentIoCaption, TheWriterRefusesWhatTheReaderWould) {
  const auto read = parseDocument(docWith(kThreeKnots));
  ASSERT_TRUE(read.ok());
  Document d = *read;
  // A line break, a C1 control, too long; and bytes that are not UTF-8 (which no JSON text can carry):
  // a lone continuation byte, a truncated sequence, an overlong "/", a UTF-16 surrogate, beyond U+10FFFF.
  const std::string tooLong(501, 'x');
  for (const std::string& bad : {std::string("a\nb"),
                                 std::string("a\xC2\x85"
                                             "b"),
                                 tooLong, std::string("a\x80"), std::string("a\xE2\x80"), std::string("\xC0\xAF"),
                                 std::string("\xED\xA0\x80"), std::string("\xF4\x90\x80\x80")}) {
    d.caption = bad;
    const auto text = serializeDocument(d);
    ASSERT_FALSE(text.ok()) << excerpt(bad);
    EXPECT_CONTAINS(text.error().message, "caption");
    EXPECT_EQ(validateDocument(d).error().message, text.error().message);
  }
  d.caption = "ok \xC0\xAF";
  EXPECT_EQ(validateDocument(d).error().message, "caption is not valid UTF-8 at byte 3");
  // The largest code points of each length are fine.
  d.caption = "\x7E \xDF\xBF \xEF\xBF\xBF \xF4\x8F\xBF\xBF";
  EXPECT_TRUE(serializeDocument(d).ok());
}

// ---- the overlays (an extension of version 1) ---------------------------------------------------------------

TEST(DocumentIoOverlays, RoundTripEveryField) {
  const std::string overlays =
      R"("overlays": {"curve": 4, "t": 1.25, "particle": true, "decasteljau": true, "hodograph": false,
      "construction": 6, "parameterizations": true, "influence": true,
      "plots": {"speed": true, "curvature": false, "arc_length": true},
      "velocity_scale": 0.5, "acceleration_scale": "auto"}, )";
  const auto d = parseDocument(docWith(kThreeKnots, "", overlays));
  ASSERT_TRUE(d.ok()) << d.error().message;
  const OverlaySettings& o = d->overlays;
  EXPECT_EQ(o.curve, std::optional<std::int64_t>(4));
  EXPECT_EQ(o.t, 1.25);
  EXPECT_TRUE(o.particle && o.decasteljau && !o.hodograph && o.parameterizations && o.influence);
  EXPECT_EQ(o.construction, std::optional<std::int64_t>(6));
  EXPECT_TRUE(o.plots.speed && !o.plots.curvature && o.plots.arcLength);
  EXPECT_EQ(o.velocityScale, std::optional<double>(0.5));
  EXPECT_FALSE(o.accelerationScale);
  const auto text = serializeDocument(*d);
  ASSERT_TRUE(text.ok()) << text.error().message;
  // One line after the view, every field written.
  EXPECT_CONTAINS(*text,
                  "},\n \"overlays\": {\"curve\": 4, \"t\": 1.25, \"particle\": true, \"decasteljau\": true, "
                  "\"hodograph\": false, \"construction\": 6, \"parameterizations\": true, \"influence\": true, "
                  "\"plots\": {\"speed\": true, \"curvature\": false, \"arc_length\": true}, \"velocity_scale\": 0.5, "
                  "\"acceleration_scale\": \"auto\"},\n \"curves\": [");
  const auto back = parseDocument(*text);
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_EQ(*back, *d);
  EXPECT_EQ(*serializeDocument(*back), *text);
}

TEST(DocumentIoOverlays, AbsentEmptyOrDefaultIsNotWrittenAndPartialKeepsTheDefaults) {
  const auto plain = parseDocument(docWith(kThreeKnots));
  ASSERT_TRUE(plain.ok());
  for (const std::string& top : {std::string(), std::string(R"("overlays": {}, )"),
                                 std::string(R"("overlays": {"t": 0, "particle": false, "velocity_scale": "auto",
                                                "curve": null, "plots": {}}, )")}) {
    SCOPED_TRACE(top);
    const auto d = parseDocument(docWith(kThreeKnots, "", top));
    ASSERT_TRUE(d.ok()) << d.error().message;
    EXPECT_EQ(d->overlays, OverlaySettings{});
    EXPECT_EQ(*d, *plain);
    EXPECT_EQ(serializeDocument(*d)->find("overlays"), std::string::npos);
  }
  const auto partial = parseDocument(docWith(kThreeKnots, "", R"("overlays": {"particle": true}, )"));
  ASSERT_TRUE(partial.ok());
  OverlaySettings expected;
  expected.particle = true;
  EXPECT_EQ(partial->overlays, expected);
  // Ids that name nothing are kept (the overlay draws nothing), not refused.
  const auto nowhere = parseDocument(docWith(kThreeKnots, "", R"("overlays": {"curve": 99, "construction": 98}, )"));
  ASSERT_TRUE(nowhere.ok()) << nowhere.error().message;
  EXPECT_EQ(nowhere->overlays.curve, std::optional<std::int64_t>(99));
  EXPECT_CONTAINS(*serializeDocument(*nowhere), "\"curve\": 99, ");
  // Unknown fields inside are ignored, as everywhere.
  EXPECT_TRUE(parseDocument(docWith(kThreeKnots, "", R"("overlays": {"comb_for_later": 3}, )")).ok());
}

TEST(DocumentIoOverlays, WrongTypesAndValuesAreRefusedByName) {
  const std::pair<std::string, std::string> cases[] = {
      {R"("overlays": 3)", "overlays must be an object (got 3)"},
      {R"("overlays": {"particle": 1})", "overlays: particle must be true or false (got 1)"},
      {R"("overlays": {"t": "0.5"})", R"(overlays: t must be a number (got "0.5"))"},
      {R"("overlays": {"t": 1e16})", "overlays: t must be finite and at most 1e15 in magnitude (got 1e+16)"},
      {R"("overlays": {"curve": 1.5})", "overlays: curve must be a positive integer id (got 1.5)"},
      {R"("overlays": {"curve": "4"})", R"(overlays: curve must be a positive integer id (got "4"))"},
      {R"("overlays": {"construction": 0})", "overlays: construction must be a positive integer id (got 0)"},
      {R"("overlays": {"plots": true})", "overlays: plots must be an object (got true)"},
      {R"("overlays": {"plots": {"arc_length": "yes"}})",
       R"(overlays: plots arc_length must be true or false (got "yes"))"},
      {R"("overlays": {"velocity_scale": -1})", R"(overlays: velocity_scale must be "auto" or positive (got -1))"},
      {R"("overlays": {"acceleration_scale": 0})",
       R"(overlays: acceleration_scale must be "auto" or positive (got 0))"},
      {R"("overlays": {"acceleration_scale": "big"})",
       R"(overlays: acceleration_scale must be "auto" or a number (got "big"))"},
  };
  for (const auto& [top, message] : cases) {
    SCOPED_TRACE(top);
    const std::string got = refusal(docWith(kThreeKnots, "", top + ", "));
    if (top.find("1e16") != std::string::npos) {
      EXPECT_CONTAINS(got, "overlays: t must be finite and at most 1e15 in magnitude");
    } else {
      EXPECT_EQ(got, message);
    }
  }
}

TEST(DocumentIoOverlays, ParameterizationsMayBeAListOfThoseShown) {
  // A list means on, with those shown; aliases read as their names; written back in the enum's order.
  const auto d = parseDocument(
      docWith(kThreeKnots, "", R"("overlays": {"parameterizations": ["foley", "nielson", "uniform"]}, )"));
  ASSERT_TRUE(d.ok()) << d.error().message;
  EXPECT_TRUE(d->overlays.parameterizations);
  const std::array<bool, 5> shown = {true, false, false, true, true};  // uniform, foley, affine
  EXPECT_EQ(d->overlays.parameterizationShown, shown);
  const auto text = serializeDocument(*d);
  ASSERT_TRUE(text.ok()) << text.error().message;
  EXPECT_CONTAINS(*text, R"("parameterizations": ["uniform", "foley", "affine"], "influence")");
  const auto back = parseDocument(*text);
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_EQ(*back, *d);
  // An empty list: on, none but the curve itself.
  const auto none = parseDocument(docWith(kThreeKnots, "", R"("overlays": {"parameterizations": []}, )"));
  ASSERT_TRUE(none.ok()) << none.error().message;
  EXPECT_TRUE(none->overlays.parameterizations);
  EXPECT_EQ(none->overlays.parameterizationShown, (std::array<bool, 5>{}));
  EXPECT_CONTAINS(*serializeDocument(*none), R"("parameterizations": [], )");
  EXPECT_EQ(*parseDocument(*serializeDocument(*none)), *none);
  // Every one listed is the same as true, and is written as true; true and false show every one.
  const auto all = parseDocument(
      docWith(kThreeKnots, "",
              R"("overlays": {"parameterizations": ["affine", "foley", "centripetal", "chordal", "uniform"]}, )"));
  ASSERT_TRUE(all.ok()) << all.error().message;
  OverlaySettings on;
  on.parameterizations = true;
  EXPECT_EQ(all->overlays, on);
  EXPECT_CONTAINS(*serializeDocument(*all), R"("parameterizations": true, )");
  for (const char* b : {"true", "false"}) {
    const auto plain =
        parseDocument(docWith(kThreeKnots, "", std::string(R"("overlays": {"parameterizations": )") + b + "}, "));
    ASSERT_TRUE(plain.ok()) << plain.error().message;
    EXPECT_EQ(plain->overlays.parameterizations, std::string(b) == "true");
    EXPECT_EQ(plain->overlays.parameterizationShown, (std::array<bool, 5>{true, true, true, true, true}));
  }
}

TEST(DocumentIoOverlays, ParameterizationCombsAreWrittenOnlyWhenOn) {
  const auto d = parseDocument(
      docWith(kThreeKnots, "", R"("overlays": {"parameterizations": ["foley"], "parameterization_combs": true}, )"));
  ASSERT_TRUE(d.ok()) << d.error().message;
  EXPECT_TRUE(d->overlays.parameterizationCombs);
  const auto text = serializeDocument(*d);
  EXPECT_CONTAINS(*text, R"("parameterizations": ["foley"], "parameterization_combs": true, "influence": false)");
  EXPECT_EQ(*parseDocument(*text), *d);
  Document plain = *d;
  plain.overlays.parameterizationCombs = false;
  EXPECT_EQ(serializeDocument(plain)->find("parameterization_combs"), std::string::npos);
  EXPECT_EQ(refusal(docWith(kThreeKnots, "", R"("overlays": {"parameterization_combs": "yes"}, )")),
            R"(overlays: parameterization_combs must be true or false (got "yes"))");
}

TEST(DocumentIoOverlays, AnUnknownParameterizationIsRefusedByName) {
  const std::pair<std::string, std::string> cases[] = {
      {R"("overlays": {"parameterizations": ["chordal", "foly"]})",
       R"(overlays: parameterizations: unknown parameterization "foly" (expected uniform, chordal, centripetal, foley or affine))"},
      {R"("overlays": {"parameterizations": [3]})", "overlays: parameterizations: a name must be a string (got 3)"},
      {R"("overlays": {"parameterizations": "chordal"})",
       R"(overlays: parameterizations must be true, false or a list of names (got "chordal"))"},
      {R"("overlays": {"parameterizations": ["foley", "foley"]})",
       R"(overlays: parameterizations: "foley" is listed twice)"},
  };
  for (const auto& [top, message] : cases) {
    SCOPED_TRACE(top);
    EXPECT_EQ(refusal(docWith(kThreeKnots, "", top + ", ")), message);
  }
}

TEST(DocumentIoOverlays, TheWriterRefusesWhatTheReaderWould) {
  Document d = *parseDocument(docWith(kThreeKnots));
  d.overlays.t = std::numeric_limits<double>::infinity();
  EXPECT_EQ(serializeDocument(d).error().message,
            "overlays: t must be finite and at most 1e15 in magnitude (got infinity)");
  d.overlays.t = 0.5;
  d.overlays.velocityScale = -2.0;
  EXPECT_EQ(validateDocument(d).error().message, R"(overlays: velocity_scale must be "auto" or positive (got -2))");
  d.overlays.velocityScale = std::nullopt;
  d.overlays.curve = 0;
  EXPECT_EQ(validateDocument(d).error().message, "overlays: curve must be a positive integer id (got 0)");
  d.overlays.curve = kMaxId;
  EXPECT_TRUE(serializeDocument(d).ok());
}

// ---- refusals: each names what is wrong and where ----------------------------------------------------------

TEST(DocumentIoRefuse, OtherFormat) {
  const std::string m = refusal(R"({"format": "svg-ish", "version": 1, "curves": []})");
  EXPECT_CONTAINS(m, "svg-ish");
  EXPECT_CONTAINS(m, "continuum-document");
  EXPECT_CONTAINS(refusal(R"({"version": 1, "curves": []})"), "missing field format");
}

TEST(DocumentIoRefuse, NewerVersionNamesBothVersions) {
  EXPECT_EQ(refusal(R"({"format": "continuum-document", "version": 3, "curves": []})"),
            "document version 3 is newer than this program's version 1");
  EXPECT_CONTAINS(refusal(R"({"format": "continuum-document", "version": 0, "curves": []})"), "version 0");
  EXPECT_CONTAINS(refusal(R"({"format": "continuum-document", "version": "1", "curves": []})"), "version");
  EXPECT_CONTAINS(refusal(R"({"format": "continuum-document", "curves": []})"), "missing field version");
}

TEST(DocumentIoRefuse, MissingKnotFieldNamesCurveAndKnot) {
  const std::string m = refusal(docWith(kKnot0 + ", " + replaced(kKnot1, R"("t": 2, )", "")));
  EXPECT_EQ(m, "curve 4, knot 1: missing field t");
  EXPECT_EQ(refusal(docWith(kKnot0 + ", " + replaced(kKnot1, R"("mode": "g1")", R"("x": 0)"))),
            "curve 4, knot 1: missing field mode");
  EXPECT_EQ(refusal(docWith(replaced(kKnot0, R"("in": [-0.5, 0], )", "") + ", " + kKnot1)),
            "curve 4, knot 0: missing field in");
  EXPECT_CONTAINS(refusal(R"({"format": "continuum-document", "version": 1, "curves": [{"id": 4, "knots": []}]})"),
                  "curve 4: missing field kind");
  EXPECT_CONTAINS(refusal(R"({"format": "continuum-document", "version": 1})"), "missing field curves");
}

TEST(DocumentIoRefuse, IllTypedFieldNamesCurveAndKnot) {
  EXPECT_EQ(refusal(docWith(kKnot0 + ", " + replaced(kKnot1, R"("p": [1, 1])", R"("p": "1,1")"))),
            "curve 4, knot 1: p must be a point [x, y] (got \"1,1\")");
  EXPECT_CONTAINS(refusal(docWith(kKnot0 + ", " + replaced(kKnot1, R"("p": [1, 1])", R"("p": [1, 1, 0])"))),
                  "curve 4, knot 1: p must be a point");
  EXPECT_CONTAINS(refusal(docWith(kThreeKnots, R"("closed": "no", )")), "curve 4: closed must be true or false");
  EXPECT_CONTAINS(refusal(docWith(kThreeKnots, R"("style": {"width": "2"}, )")), "curve 4: style width");
  EXPECT_CONTAINS(refusal(R"({"format": "continuum-document", "version": 1,
                             "curves": [{"id": 4, "kind": "handles", "knots": {"a": 1}}]})"),
                  "curve 4: knots must be an array");
  EXPECT_CONTAINS(refusal(R"({"format": "continuum-document", "version": 1, "curves": [7]})"),
                  "curve at index 0 must be an object");
}

TEST(DocumentIoRefuse, BadIds) {
  EXPECT_CONTAINS(refusal(docWith(replaced(kKnot0, R"("id": 5)", R"("id": 0)") + ", " + kKnot1)),
                  "curve 4, knot 0: id must be a positive integer (got 0)");
  EXPECT_CONTAINS(refusal(docWith(replaced(kKnot0, R"("id": 5)", R"("id": 5.5)") + ", " + kKnot1)),
                  "curve 4, knot 0: id must be a positive integer (got 5.5)");
  EXPECT_CONTAINS(refusal(replaced(docWith(kThreeKnots), R"("id": 4)", R"("id": -4)")),
                  "curve at index 0: id must be a positive integer (got -4)");
  // Integral ids written with a fraction read as integers.
  const auto r = parseDocument(docWith(replaced(kKnot0, R"("id": 5)", R"("id": 5.0)") + ", " + kKnot1));
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(r->curves[0].knots[0].id, 5);
}

TEST(DocumentIoRefuse, DuplicateKnotIdSaysWhichAndWhere) {
  const std::string m = refusal(docWith(kKnot0 + ", " + kKnot1 + ", " + replaced(kKnot2, R"("id": 7)", R"("id": 5)")));
  EXPECT_EQ(m, "curve 4, knot 2: id 5 is already used by curve 4, knot 0");
}

TEST(DocumentIoRefuse, CurveAndKnotIdsShareOneSpace) {
  // Knot 1 of curve 4 takes id 4, the curve's own id.
  EXPECT_EQ(refusal(docWith(kKnot0 + ", " + replaced(kKnot1, R"("id": 6)", R"("id": 4)"))),
            "curve 4, knot 1: id 4 is already used by curve 4");
  // A second curve reuses knot id 6 as its curve id.
  const std::string two = R"({"format": "continuum-document", "version": 1, "curves": [
    {"id": 1, "kind": "handles", "knots": [)" +
                          kKnot0 + ", " + kKnot1 + R"(]},
    {"id": 6, "kind": "handles", "knots": [)" +
                          replaced(kKnot0, R"("id": 5)", R"("id": 8)") + ", " +
                          replaced(kKnot1, R"("id": 6)", R"("id": 9)") + R"(]}]})";
  EXPECT_EQ(refusal(two), "curve 6: id 6 is already used by curve 1, knot 1");
}

TEST(DocumentIoRefuse, NonIncreasingTNamesCurveAndKnot) {
  EXPECT_EQ(
      refusal(docWith(replaced(kKnot0, R"("t": 0)", R"("t": 1)") + ", " + replaced(kKnot1, R"("t": 2)", R"("t": 2)") +
                      ", " + replaced(kKnot2, R"("t": 3)", R"("t": 1.5)"))),
      "curve 4, knot 2: t does not increase (1.5 after 2)");
  EXPECT_EQ(refusal(docWith(kKnot0 + ", " + replaced(kKnot1, R"("t": 2)", R"("t": 0)"))),
            "curve 4, knot 1: t does not increase (0 after 0)");
}

TEST(DocumentIoRefuse, ClosedCurveNeedsTCloseAfterTheLastT) {
  EXPECT_EQ(refusal(docWith(kThreeKnots, R"("closed": true, )")),
            "curve 4: a closed curve needs t_close (the parameter at which knot 0 is reached again)");
  EXPECT_EQ(refusal(docWith(kThreeKnots, R"("closed": true, "t_close": 3, )")),
            "curve 4: t_close 3 must be greater than the last knot's t (3)");
  EXPECT_CONTAINS(refusal(docWith(kThreeKnots, R"("closed": true, "t_close": null, )")), "curve 4: t_close");
  const auto ok = parseDocument(docWith(kThreeKnots, R"("closed": true, "t_close": 3.25, )"));
  ASSERT_TRUE(ok.ok()) << ok.error().message;
  EXPECT_TRUE(ok->curves[0].closed);
  EXPECT_EQ(ok->curves[0].tClose, 3.25);
}

TEST(DocumentIoRefuse, UnknownMode) {
  EXPECT_EQ(refusal(docWith(kKnot0 + ", " + replaced(kKnot1, R"("g1")", R"("g3")"))),
            "curve 4, knot 1: unknown mode \"g3\" (expected c0, g1, c1, g2 or c2)");
}

TEST(DocumentIoRefuse, UnknownKind) {
  EXPECT_EQ(refusal(replaced(docWith(kThreeKnots), R"("handles")", R"("bspline")")),
            "curve 4: unknown kind \"bspline\" (expected handles or interpolate)");
}

TEST(DocumentIoRefuse, UnknownInterpolationNames) {
  EXPECT_CONTAINS(refusal(docWith(kThreeKnots, R"("interpolation": {"parameterization": "arc"}, )")),
                  "curve 4: interpolation parameterization: unknown parameterization \"arc\"");
  EXPECT_CONTAINS(refusal(docWith(kThreeKnots, R"("interpolation": {"end": ["natural", "free"]}, )")),
                  "curve 4: interpolation end[1]: unknown end condition \"free\"");
  EXPECT_CONTAINS(refusal(docWith(kThreeKnots, R"("interpolation": {"start_tangent": [1]}, )")),
                  "curve 4: interpolation: start_tangent must be a point");
}

TEST(DocumentIoRefuse, TooFewKnots) {
  EXPECT_EQ(refusal(docWith(kKnot0)), "curve 4: an open curve needs at least 2 knots (has 1)");
  EXPECT_EQ(refusal(docWith(kKnot0 + ", " + kKnot1, R"("closed": true, "t_close": 5, )")),
            "curve 4: a closed curve needs at least 3 knots (has 2)");
}

TEST(DocumentIoRefuse, OverflowingNumber) {
  // Parsers turn 1e400 into infinity; nlohmann refuses it while parsing, by name.
  const std::string m = refusal(docWith(kKnot0 + ", " + replaced(kKnot1, R"("t": 2)", R"("t": 1e400)")));
  EXPECT_CONTAINS(m, "1e400");
  EXPECT_CONTAINS(m, "at line 2, column");
}

TEST(DocumentIoRefuse, NullWhereANumberBelongs) {
  EXPECT_EQ(refusal(docWith(kKnot0 + ", " + replaced(kKnot1, R"("p": [1, 1])", R"("p": [1, null])"))),
            "curve 4, knot 1: p[1] must be a number (got null)");
  EXPECT_EQ(refusal(docWith(kKnot0 + ", " + replaced(kKnot1, R"("t": 2)", R"("t": null)"))),
            "curve 4, knot 1: t must be a number (got null)");
}

TEST(DocumentIoRefuse, NumberBeyondTheLimit) {
  EXPECT_EQ(refusal(docWith(kKnot0 + ", " + replaced(kKnot1, R"("out": [1.5, 1])", R"("out": [1.5, -2e15])"))),
            "curve 4, knot 1: out[1] must be finite and at most 1e15 in magnitude (got -2e+15)");
  EXPECT_CONTAINS(refusal(docWith(kKnot0 + ", " +
                                  replaced(kKnot1, R"("out": [1.5, 1])", R"("out": [1.5, 100000000000000000000])"))),
                  "curve 4, knot 1: out[1] must be finite");
  // Exactly 1e15 is allowed.
  EXPECT_TRUE(
      parseDocument(docWith(kKnot0 + ", " + replaced(kKnot1, R"("out": [1.5, 1])", R"("out": [1.5, 1e15])"))).ok());
}

TEST(DocumentIoRefuse, BadColour) {
  for (const char* color : {R"("red")", R"("#12345")", R"("#1234567")", R"("#12345g")", "7"}) {
    const std::string m = refusal(docWith(kThreeKnots, std::string(R"("style": {"color": )") + color + "}, "));
    EXPECT_CONTAINS(m, "curve 4: style color");
  }
}

TEST(DocumentIoRefuse, BadView) {
  EXPECT_EQ(refusal(replaced(docWith(kThreeKnots), R"("x0": -1.5)", R"("x0": 1.5)")),
            "view: x0 must be less than x1 (got x0 = 1.5, x1 = 1.5)");
  EXPECT_EQ(refusal(replaced(docWith(kThreeKnots), R"("y0": -1)", R"("y0": 2)")),
            "view: y0 must be less than y1 (got y0 = 2, y1 = 1)");
  EXPECT_EQ(refusal(replaced(docWith(kThreeKnots), R"("y1": 1})", R"("y2": 1})")), "view: missing field y1");
}

TEST(DocumentIoRefuse, BadCombSettings) {
  EXPECT_CONTAINS(refusal(docWith(kThreeKnots, R"("comb": {"scale": "big"}, )")),
                  "curve 4: comb scale must be \"auto\" or a number");
  EXPECT_CONTAINS(refusal(docWith(kThreeKnots, R"("comb": {"scale": -1}, )")), "curve 4: comb scale must be");
  EXPECT_CONTAINS(refusal(docWith(kThreeKnots, R"("comb": {"density": 0}, )")), "curve 4: comb density");
  EXPECT_CONTAINS(refusal(docWith(kThreeKnots, R"("comb": {"on": 1}, )")), "curve 4: comb on");
}

TEST(DocumentIoRefuse, NotJsonSaysWhere) {
  const std::string m = refusal("{\"format\": \"continuum-document\",\n \"version\": 1,\n \"curves\": [}");
  EXPECT_CONTAINS(m, "not valid JSON");
  EXPECT_CONTAINS(m, "line 3");
  EXPECT_CONTAINS(refusal("[1, 2]"), "must be a JSON object");
  EXPECT_CONTAINS(refusal(""), "not valid JSON");
}

// ---- writing ------------------------------------------------------------------------------------------------

/// Random finite doubles over many magnitudes, including negative zero, within the limit of 1e15.
double randomNumber(std::mt19937_64& rng) {
  std::uniform_int_distribution<int> pick(0, 9);
  switch (pick(rng)) {
    case 0:
      return 0.0;
    case 1:
      return -0.0;
    case 2:
      return static_cast<double>(std::uniform_int_distribution<int>(-1000, 1000)(rng));
    case 3:
      return std::uniform_real_distribution<double>(-1e15, 1e15)(rng);
    default: {
      const double mantissa = std::uniform_real_distribution<double>(-1.0, 1.0)(rng);
      return std::ldexp(mantissa, std::uniform_int_distribution<int>(-1070, 49)(rng));
    }
  }
}

Vec2 randomVec(std::mt19937_64& rng) {
  return {randomNumber(rng), randomNumber(rng)};
}

Document randomDocument(std::mt19937_64& rng) {
  auto coin = [&] { return std::uniform_int_distribution<int>(0, 1)(rng) == 1; };
  auto below = [&](int n) { return std::uniform_int_distribution<int>(0, n - 1)(rng); };
  Document d;
  d.view.x0 = std::uniform_real_distribution<double>(-1e6, 1e6)(rng);
  d.view.x1 = d.view.x0 + std::ldexp(1.0 + std::uniform_real_distribution<double>(0, 1)(rng), below(40));
  d.view.y0 = std::uniform_real_distribution<double>(-1e6, 1e6)(rng);
  d.view.y1 = d.view.y0 + std::ldexp(1.0 + std::uniform_real_distribution<double>(0, 1)(rng), below(40));
  // Unique ids in a scrambled order, some of them large.
  std::vector<std::int64_t> ids;
  const int curves = below(4);
  std::int64_t id = 1 + below(1000);
  for (int i = 0; i < 200; ++i) ids.push_back(id += 1 + below(coin() ? 3 : 1'000'000'000));
  std::shuffle(ids.begin(), ids.end(), rng);
  std::size_t nextId = 0;
  for (int ci = 0; ci < curves; ++ci) {
    Curve c;
    c.id = ids[nextId++];
    c.closed = coin();
    c.kind = coin() ? CurveKind::Handles : CurveKind::Interpolate;
    const int n = (c.closed ? 3 : 2) + below(8);
    double t = std::uniform_real_distribution<double>(-100, 100)(rng);
    for (int k = 0; k < n; ++k) {
      Knot knot;
      knot.id = ids[nextId++];
      knot.p = randomVec(rng);
      knot.in = randomVec(rng);
      knot.out = randomVec(rng);
      knot.t = t;
      t += std::ldexp(1.0 + std::uniform_real_distribution<double>(0, 1)(rng), below(10) - 5);
      knot.mode = static_cast<KnotMode>(below(5));
      c.knots.push_back(knot);
    }
    c.tClose = c.closed ? t : (coin() ? 0.0 : randomNumber(rng));
    c.interpolation.parameterization = static_cast<Parameterization>(below(5));
    c.interpolation.end[0] = static_cast<EndCondition>(below(5));
    c.interpolation.end[1] = static_cast<EndCondition>(below(5));
    if (coin()) c.interpolation.startTangent = randomVec(rng);
    if (coin()) c.interpolation.endTangent = randomVec(rng);
    c.comb.on = coin();
    if (coin()) c.comb.scale = std::ldexp(std::uniform_real_distribution<double>(0.5, 1)(rng), below(60) - 30);
    c.comb.density = 1 + below(64);
    c.style.width = std::uniform_real_distribution<double>(0.1, 20)(rng);
    const char* hex = "0123456789abcdefABCDEF";
    char color[8] = "#";
    for (int k = 1; k <= 6; ++k) color[k] = hex[below(22)];
    c.style.color.assign(color, 7);  // built in a buffer: GCC 12 warns falsely (-Wrestrict) on string +=
    d.curves.push_back(std::move(c));
  }
  return d;
}

TEST(DocumentIoWrite, RandomDocumentsRoundTripExactly) {
  std::mt19937_64 rng(20240611);
  for (int i = 0; i < 300; ++i) {
    const Document d = randomDocument(rng);
    const auto text = serializeDocument(d);
    ASSERT_TRUE(text.ok()) << "document " << i << ": " << text.error().message;
    const auto back = parseDocument(*text);
    ASSERT_TRUE(back.ok()) << "document " << i << ": " << back.error().message << "\n" << *text;
    ASSERT_EQ(*back, d) << "document " << i << "\n" << *text;
    // Writing what was read gives the same text.
    const auto again = serializeDocument(*back);
    ASSERT_TRUE(again.ok());
    ASSERT_EQ(*again, *text) << "document " << i;
  }
}

TEST(DocumentIoWrite, RandomDoublesReadBackBitForBit) {
  // operator== would accept -0.0 for 0.0; this compares the bits. 5000 knots carry 20,000 random doubles
  // through one write and one read.
  std::mt19937_64 rng(7);
  Document d;
  Curve c;
  c.id = 1;
  constexpr int kKnots = 5000;
  std::vector<double> xs;
  for (int i = 0; i < kKnots; ++i) {
    Knot k;
    k.id = i + 2;
    k.t = i;
    const double x = randomNumber(rng);
    xs.push_back(x);
    k.p = {x, -x};
    k.in = {x * 0.1, x / 3};
    c.knots.push_back(k);
  }
  d.curves.push_back(c);
  const auto text = serializeDocument(d);
  ASSERT_TRUE(text.ok()) << text.error().message;
  const auto back = parseDocument(*text);
  ASSERT_TRUE(back.ok()) << back.error().message;
  for (int i = 0; i < kKnots; ++i) {
    const double x = xs[i];
    const Knot& k = back->curves[0].knots[i];
    ASSERT_EQ(std::bit_cast<std::uint64_t>(k.p.x), std::bit_cast<std::uint64_t>(x)) << x;
    ASSERT_EQ(std::bit_cast<std::uint64_t>(k.p.y), std::bit_cast<std::uint64_t>(-x)) << x;
    ASSERT_EQ(std::bit_cast<std::uint64_t>(k.in.x), std::bit_cast<std::uint64_t>(x * 0.1)) << x;
    ASSERT_EQ(std::bit_cast<std::uint64_t>(k.in.y), std::bit_cast<std::uint64_t>(x / 3)) << x;
  }
}

TEST(DocumentIoWrite, ExtremeDoubles) {
  Document d;
  Curve c;
  c.id = 1;
  c.knots.resize(2);
  c.knots[0].id = 2;
  c.knots[1].id = 3;
  c.knots[0].t = -1e15;
  c.knots[1].t = 1e15;
  c.knots[0].p = {std::numeric_limits<double>::denorm_min(), std::numeric_limits<double>::min()};
  c.knots[1].p = {0.1 + 0.2, 1.0 / 3.0};
  c.knots[1].in = {std::nextafter(1e15, 0.0), -std::nextafter(1.0, 2.0)};
  d.curves.push_back(c);
  const auto text = serializeDocument(d);
  ASSERT_TRUE(text.ok()) << text.error().message;
  const auto back = parseDocument(*text);
  ASSERT_TRUE(back.ok()) << back.error().message << "\n" << *text;
  EXPECT_EQ(*back, d) << *text;
}

TEST(DocumentIoWrite, RefusesNonFiniteNumbersInsteadOfWritingNull) {
  Document d;
  Curve c;
  c.id = 1;
  c.knots.resize(3);
  for (int i = 0; i < 3; ++i) {
    c.knots[i].id = 2 + i;
    c.knots[i].t = i;
  }
  c.knots[2].out.y = std::numeric_limits<double>::quiet_NaN();
  d.curves.push_back(c);
  auto r = serializeDocument(d);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message, "curve 1, knot 2: out[1] must be finite and at most 1e15 in magnitude (got NaN)");
  d.curves[0].knots[2].out.y = 0;
  d.curves[0].knots[1].t = std::numeric_limits<double>::infinity();
  r = serializeDocument(d);
  ASSERT_FALSE(r.ok());
  EXPECT_CONTAINS(r.error().message, "curve 1, knot 1: t must be finite");
  d.curves[0].knots[1].t = 1;
  d.view.x1 = 2e15;
  r = serializeDocument(d);
  ASSERT_FALSE(r.ok());
  EXPECT_CONTAINS(r.error().message, "view: x1");
  d.view = WorldRect{};
  EXPECT_TRUE(serializeDocument(d).ok());
  EXPECT_TRUE(validateDocument(d).ok());
}

TEST(DocumentIoWrite, RefusesWhatTheReaderWouldRefuse) {
  Document d;
  Curve c;
  c.id = 1;
  c.knots.resize(2);
  c.knots[0].id = 2;
  c.knots[1].id = 1;  // the curve's id
  c.knots[1].t = 1;
  d.curves.push_back(c);
  const auto r = serializeDocument(d);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message, "curve 1, knot 1: id 1 is already used by curve 1");
  EXPECT_EQ(validateDocument(d).error().message, r.error().message);
}

TEST(DocumentIoWrite, LayoutIsOneKnotPerLine) {
  Document d;
  Curve c;
  c.id = 1;
  c.knots = {Knot{.id = 2, .p = {0, 0}, .in = {-0.3, 0}, .out = {0.3, 0}, .t = 0, .mode = KnotMode::C1},
             Knot{.id = 3, .p = {1, 0.5}, .in = {0.7, 0.5}, .out = {1.3, 0.5}, .t = 1.25, .mode = KnotMode::C2}};
  d.curves.push_back(c);
  const auto text = serializeDocument(d);
  ASSERT_TRUE(text.ok());
  EXPECT_EQ(*text, R"({"format": "continuum-document", "version": 1,
 "view": {"x0": -1.5, "y0": -1, "x1": 1.5, "y1": 1},
 "curves": [
  {"id": 1, "closed": false, "kind": "handles",
   "knots": [
    {"id": 2, "p": [0, 0], "in": [-0.3, 0], "out": [0.3, 0], "t": 0, "mode": "c1"},
    {"id": 3, "p": [1, 0.5], "in": [0.7, 0.5], "out": [1.3, 0.5], "t": 1.25, "mode": "c2"}
   ],
   "interpolation": {"parameterization": "chordal", "end": ["natural", "natural"], "start_tangent": null, "end_tangent": null},
   "comb": {"on": false, "scale": "auto", "density": 16},
   "style": {"width": 2, "color": "#1f3a93"}}
 ]}
)");
}

// ---- files --------------------------------------------------------------------------------------------------

Document bigDocument(int knots) {
  Document d;
  Curve c;
  c.id = 1;
  for (int i = 0; i < knots; ++i) {
    const double x = 0.001 * i + 1.0 / 3.0;
    c.knots.push_back(Knot{.id = 2 + i, .p = {x, -x}, .in = {x - 0.1, -x}, .out = {x + 0.1, -x}, .t = x});
  }
  d.curves.push_back(c);
  return d;
}

TEST(DocumentIoFile, SaveReplacesContentAndLeavesNoTemporary) {
  TempDir dir;
  const fs::path path = dir.path() / "a.continuum.json";
  spit(path, "old content");
  const Document d = bigDocument(10);
  const Status s = saveDocument(d, path.string());
  ASSERT_TRUE(s.ok()) << s.error().message;
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"a.continuum.json"});
  EXPECT_EQ(slurp(path), *serializeDocument(d));
  const auto back = loadDocument(path.string());
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_EQ(*back, d);
  // A save into a new file creates it.
  ASSERT_TRUE(saveDocument(d, (dir.path() / "b.continuum.json").string()).ok());
  EXPECT_EQ(dir.entries(), (std::vector<std::string>{"a.continuum.json", "b.continuum.json"}));
}

TEST(DocumentIoFile, FailedSaveLeavesOldFileIntact) {
  TempDir dir;
  const fs::path path = dir.path() / "keep.continuum.json";
  const std::string old = *serializeDocument(bigDocument(3));
  spit(path, old);
  const Document big = bigDocument(3000);  // about 300 kB of text
  ASSERT_GT(serializeDocument(big)->size(), 100000u);

  // Files may not grow beyond 8 kB; with SIGXFSZ ignored, write() fails with EFBIG half-way through.
  rlimit saved{};
  ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &saved), 0);
  rlimit small = saved;
  small.rlim_cur = 8192;
  const auto oldHandler = std::signal(SIGXFSZ, SIG_IGN);
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &small), 0);
  const Status s = saveDocument(big, path.string());
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &saved), 0);
  std::signal(SIGXFSZ, oldHandler);

  ASSERT_FALSE(s.ok());
  EXPECT_CONTAINS(s.error().message, path.string());
  EXPECT_CONTAINS(s.error().message, std::strerror(EFBIG));
  EXPECT_EQ(slurp(path), old);
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"keep.continuum.json"});
}

TEST(DocumentIoFile, SaveIntoMissingFolderNamesThePath) {
  TempDir dir;
  const std::string path = (dir.path() / "no-such-folder" / "x.continuum.json").string();
  const Status s = writeFileAtomic(path, "{}");
  ASSERT_FALSE(s.ok());
  EXPECT_CONTAINS(s.error().message, path);
  EXPECT_CONTAINS(s.error().message, std::strerror(ENOENT));
}

TEST(DocumentIoFile, SaveRefusesInvalidDocumentAndWritesNothing) {
  TempDir dir;
  const fs::path path = dir.path() / "x.continuum.json";
  spit(path, "old");
  Document d = bigDocument(2);
  d.curves[0].knots[1].t = d.curves[0].knots[0].t;
  const Status s = saveDocument(d, path.string());
  ASSERT_FALSE(s.ok());
  EXPECT_CONTAINS(s.error().message, "curve 1, knot 1: t does not increase");
  EXPECT_EQ(slurp(path), "old");
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"x.continuum.json"});
}

TEST(DocumentIoFile, ReadsEveryByteWhateverTheSize) {
  // The string is sized from fstat; sizes around the old 64 KB read chunk and a file whose fstat size is 0
  // although it has contents (/proc) take the other path, growing by doubling.
  TempDir dir;
  std::mt19937 rng(5);
  for (std::size_t size : {std::size_t{0}, std::size_t{1}, std::size_t{65535}, std::size_t{65536}, std::size_t{65537},
                           std::size_t{300001}}) {
    std::string bytes(size, '\0');
    for (char& c : bytes) c = static_cast<char>(rng());
    const fs::path path = dir.path() / ("bytes-" + std::to_string(size));
    spit(path, bytes);
    const auto r = readFile(path.string());
    ASSERT_TRUE(r.ok()) << r.error().message;
    EXPECT_TRUE(*r == bytes) << "size " << size << ": read " << r->size();
  }
  const auto status = readFile("/proc/self/status");
  ASSERT_TRUE(status.ok()) << status.error().message;
  EXPECT_CONTAINS(*status, "Name:");
  EXPECT_CONTAINS(*status, "VmPeak:");
}

TEST(DocumentIoFile, ReadErrorsNameThePath) {
  TempDir dir;
  const std::string missing = (dir.path() / "missing.json").string();
  auto r = readFile(missing);
  ASSERT_FALSE(r.ok());
  EXPECT_CONTAINS(r.error().message, missing);
  EXPECT_CONTAINS(r.error().message, std::strerror(ENOENT));
  r = readFile(dir.path().string());
  ASSERT_FALSE(r.ok());
  EXPECT_CONTAINS(r.error().message, std::strerror(EISDIR));
  const fs::path bad = dir.path() / "bad.continuum.json";
  spit(bad, R"({"format": "continuum-document", "version": 2, "curves": []})");
  const auto l = loadDocument(bad.string());
  ASSERT_FALSE(l.ok());
  EXPECT_EQ(l.error().message, bad.string() + ": document version 2 is newer than this program's version 1");
}

TEST(DocumentIoFile, LoadsTestData) {
  const auto d = loadDocument(std::string(CONTINUUM_TEST_DATA_DIR) + "/io/two-curves.continuum.json");
  ASSERT_TRUE(d.ok()) << d.error().message;
  ASSERT_EQ(d->curves.size(), 2u);
  EXPECT_TRUE(d->curves[1].closed);
  EXPECT_EQ(d->nextId(), 12);
}

// ---- detection and import -----------------------------------------------------------------------------------

TEST(DocumentIoDetect, EachInputKind) {
  EXPECT_EQ(detectInputKind(R"({"format": "continuum-document", "version": 1, "curves": []})"), InputKind::Document);
  EXPECT_EQ(detectInputKind(R"({"format": "continuum-document", "version": 9})"), InputKind::Document);
  EXPECT_EQ(detectInputKind(R"({"points": [[0, 0], [1, 1]]})"), InputKind::FitInput);
  EXPECT_EQ(detectInputKind(R"({"degree": 3, "knots": [0, 1], "control_points": []})"), InputKind::Spline);
  EXPECT_EQ(detectInputKind(R"({"knots": [0, 1], "segments": []})"), InputKind::Spline);
  EXPECT_EQ(detectInputKind(R"({"format": "other", "curves": []})"), InputKind::Unknown);
  EXPECT_EQ(detectInputKind(R"({"knots": [0, 1]})"), InputKind::Unknown);
  EXPECT_EQ(detectInputKind(R"([1, 2, 3])"), InputKind::Unknown);
  EXPECT_EQ(detectInputKind("not json"), InputKind::Unknown);
  EXPECT_EQ(detectInputKind(""), InputKind::Unknown);
}

TEST(DocumentIoOpen, DocumentIsNotImported) {
  const auto r = openInput(docWith(kThreeKnots));
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(r->kind, InputKind::Document);
  EXPECT_FALSE(r->imported);
  EXPECT_EQ(r->document, *parseDocument(docWith(kThreeKnots)));
  // A broken document gives the reader's message.
  EXPECT_EQ(openInput(docWith(kKnot0)).error().message, "curve 4: an open curve needs at least 2 knots (has 1)");
}

TEST(DocumentIoOpen, UnknownAndBrokenInputs) {
  EXPECT_EQ(openInput(R"({"hello": 1})").error().message, "unknown input kind");
  EXPECT_EQ(openInput(R"([[0, 0], [1, 1]])").error().message, "unknown input kind");
  const std::string m = openInput("{\"points\": [[0, 0], [1, 1]]\n,,}").error().message;
  EXPECT_CONTAINS(m, "not valid JSON");
  EXPECT_CONTAINS(m, "line 2, column 2");
}

TEST(DocumentIoOpen, FitInputBecomesAnInterpolatingCurve) {
  const auto r = openInput(R"({"points": [[0, 0], [3, 4], [3, 0]], "parameterization": "centripetal",
                               "end": ["clamped", "bessel"], "start_tangent": [1, 0], "knots": [0, 1, 2]})");
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(r->kind, InputKind::FitInput);
  EXPECT_TRUE(r->imported);
  ASSERT_EQ(r->document.curves.size(), 1u);
  const Curve& c = r->document.curves[0];
  EXPECT_EQ(c.kind, CurveKind::Interpolate);
  EXPECT_FALSE(c.closed);
  ASSERT_EQ(c.knots.size(), 3u);
  // The file's knots are used as given (as `fit` does). Handles by hand (MATH.md §5): m0 = (1, 0) clamped;
  // Bessel end m2 = s0 + f012 (2 t2 - t0 - t1) = (3, 4) + 3 (-1.5, -4) = (-1.5, -8); the C² row at t1,
  // m0 + 4 m1 + m2 = 3 (s0 + s1) = (9, 0), gives m1 = (2.375, 2); in/out = k1 -/+ m1 / 3.
  EXPECT_EQ(c.knots[0].t, 0);
  EXPECT_EQ(c.knots[1].t, 1);
  EXPECT_EQ(c.knots[2].t, 2);
  EXPECT_EQ(c.knots[1].p, Vec2(3, 4));
  EXPECT_NEAR(c.knots[1].in.x, 3 - 2.375 / 3, 1e-14);
  EXPECT_NEAR(c.knots[1].in.y, 4 - 2.0 / 3, 1e-14);
  EXPECT_NEAR(c.knots[1].out.x, 3 + 2.375 / 3, 1e-14);
  EXPECT_NEAR(c.knots[1].out.y, 4 + 2.0 / 3, 1e-14);
  EXPECT_NEAR(c.knots[0].out.x, 1.0 / 3, 1e-14);     // k0 + m0 / 3.
  EXPECT_NEAR(c.knots[2].in.x, 3 + 1.5 / 3, 1e-14);  // k2 - m2 / 3.
  EXPECT_NEAR(c.knots[2].in.y, 0 + 8.0 / 3, 1e-14);
  EXPECT_EQ(c.interpolation.parameterization, Parameterization::Centripetal);
  EXPECT_EQ(c.interpolation.end[0], EndCondition::Clamped);
  EXPECT_EQ(c.interpolation.end[1], EndCondition::Bessel);
  EXPECT_EQ(c.interpolation.startTangent, Vec2(1, 0));
  // Fresh unique ids; view = box of the control points [0, 3 + 2.375/3] x [0, 4 + 2/3] with a margin of 5 %
  // of the larger side 14/3 on each side.
  EXPECT_EQ(c.id, 1);
  EXPECT_EQ(c.knots[0].id, 2);
  EXPECT_EQ(c.knots[2].id, 4);
  const double margin = 0.05 * 14.0 / 3.0;
  EXPECT_DOUBLE_EQ(r->document.view.x0, -margin);
  EXPECT_DOUBLE_EQ(r->document.view.y0, -margin);
  EXPECT_DOUBLE_EQ(r->document.view.x1, 3 + 2.375 / 3 + margin);
  EXPECT_DOUBLE_EQ(r->document.view.y1, 14.0 / 3.0 + margin);
}

TEST(DocumentIoOpen, ClosedFitInputAndUniformParameters) {
  const auto r = openInput(R"({"points": [[0, 0], [4, 0], [4, 3]], "closed": true, "parameterization": "uniform"})");
  ASSERT_TRUE(r.ok()) << r.error().message;
  const Curve& c = r->document.curves[0];
  EXPECT_TRUE(c.closed);
  EXPECT_EQ(c.knots[2].t, 2);
  EXPECT_EQ(c.tClose, 3);
  const auto chordal = openInput(R"({"points": [[0, 0], [4, 0], [4, 3]], "closed": true})");
  ASSERT_TRUE(chordal.ok()) << chordal.error().message;
  EXPECT_EQ(chordal->document.curves[0].knots[2].t, 7);
  EXPECT_EQ(chordal->document.curves[0].tClose, 12);  // + |(4,3) - (0,0)| = 5
}

TEST(DocumentIoOpen, FitInputRefusals) {
  EXPECT_EQ(openInput(R"({"points": [[0, 0], [1, 1], [1, 1], [2, 0]]})").error().message, "points 1 and 2 coincide");
  EXPECT_EQ(openInput(R"({"points": [[0, 0], [1, 1], [0, 0]], "closed": true})").error().message,
            "closed input repeats its first point; list each knot once");
  EXPECT_CONTAINS(openInput(R"({"points": [[0, 0]]})").error().message, "at least 2 points");
  EXPECT_CONTAINS(openInput(R"({"points": [[0, 0, 0], [1, 1, 1]]})").error().message, "3D");
  EXPECT_CONTAINS(openInput(R"({"points": [[0, 0], [1, null]]})").error().message, "points[1][1]");
  EXPECT_CONTAINS(openInput(R"({"points": [[0, 0], [1, 1]], "end": "clamped"})").error().message, "start_tangent");
  EXPECT_CONTAINS(openInput(R"({"points": [[0, 0], [1, 1]], "parameterization": "arc"})").error().message,
                  "unknown parameterization 'arc'");
}

/// Points of a cubic / quadratic Bezier by the Bernstein formulas (an independent reference).
Vec2 cubicAt(const std::vector<Vec2>& b, double u) {
  const double v = 1 - u;
  return v * v * v * b[0] + 3 * v * v * u * b[1] + 3 * v * u * u * b[2] + u * u * u * b[3];
}
Vec2 quadraticAt(const std::vector<Vec2>& b, double u) {
  const double v = 1 - u;
  return v * v * b[0] + 2 * v * u * b[1] + u * u * b[2];
}

void expectUniqueIds(const Document& d) {
  std::set<std::int64_t> ids;
  for (const Curve& c : d.curves) {
    EXPECT_TRUE(ids.insert(c.id).second) << c.id;
    for (const Knot& k : c.knots) EXPECT_TRUE(ids.insert(k.id).second) << k.id;
  }
}

TEST(DocumentIoImport, TwoMeetingCubicsBecomeOneCurveWithTheJointsMode) {
  // (b3 - b2)/1 = (1,-1) = (b1' - b0')/1: C1. Second derivatives 6(0,-1) and 6(1,2) differ, and so do the
  // curvature vectors (normal components -6/sqrt2 and 18/sqrt2 over equal speed): not C2, not G2.
  const auto r =
      openInput(R"({"knots": [0, 1, 2], "segments": [[[0,0],[1,1],[2,1],[3,0]], [[3,0],[4,-1],[6,0],[7,2]]]})");
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(r->kind, InputKind::Spline);
  EXPECT_TRUE(r->imported);
  ASSERT_EQ(r->document.curves.size(), 1u);
  const Curve& c = r->document.curves[0];
  EXPECT_EQ(c.kind, CurveKind::Handles);
  EXPECT_FALSE(c.closed);
  ASSERT_EQ(c.knots.size(), 3u);
  EXPECT_EQ(c.knots[1].mode, KnotMode::C1);
  EXPECT_EQ(c.knots[1].p, Vec2(3, 0));
  EXPECT_EQ(c.knots[1].in, Vec2(2, 1));
  EXPECT_EQ(c.knots[1].out, Vec2(4, -1));
  EXPECT_EQ(c.knots[0].out, Vec2(1, 1));
  EXPECT_EQ(c.knots[2].in, Vec2(6, 0));
  EXPECT_EQ(c.knots[0].t, 0);
  EXPECT_EQ(c.knots[2].t, 2);
  expectUniqueIds(r->document);
  // View: control box [0,7]x[-1,2], margin 5 % of 7 = 0.35.
  EXPECT_DOUBLE_EQ(r->document.view.x0, -0.35);
  EXPECT_DOUBLE_EQ(r->document.view.x1, 7.35);
  EXPECT_DOUBLE_EQ(r->document.view.y0, -1.35);
  EXPECT_DOUBLE_EQ(r->document.view.y1, 2.35);
}

TEST(DocumentIoImport, JointModesFollowWhatTheJointIs) {
  // Straight line pieces of equal speed: C2 (x'' = 0 on both sides). Then a corner (C0), then a joint with
  // the same direction but twice the speed (G2 with zero curvature on both sides, not C1).
  const auto r = openInput(R"({"knots": [0, 1, 2, 3, 4], "segments": [[[0,0],[1,0]], [[1,0],[2,0]], [[2,0],[2,1]],
                                [[2,1],[2,3]]]})");
  ASSERT_TRUE(r.ok()) << r.error().message;
  ASSERT_EQ(r->document.curves.size(), 1u);
  const Curve& c = r->document.curves[0];
  ASSERT_EQ(c.knots.size(), 5u);
  EXPECT_EQ(c.knots[1].mode, KnotMode::C2);
  EXPECT_EQ(c.knots[2].mode, KnotMode::C0);
  EXPECT_EQ(c.knots[3].mode, KnotMode::G2);
  // Linear segments elevated: handles at thirds.
  EXPECT_NEAR(c.knots[0].out.x, 1.0 / 3.0, 1e-16);
  EXPECT_EQ(c.knots[0].out.y, 0);
}

TEST(DocumentIoImport, AGapMakesTwoCurves) {
  const auto r =
      openInput(R"({"knots": [0, 1, 2], "segments": [[[0,0],[1,1],[2,1],[3,0]], [[3,0.5],[4,-1],[6,0],[7,2]]]})");
  ASSERT_TRUE(r.ok()) << r.error().message;
  ASSERT_EQ(r->document.curves.size(), 2u);
  for (const Curve& c : r->document.curves) {
    EXPECT_EQ(c.knots.size(), 2u);
    EXPECT_FALSE(c.closed);
  }
  EXPECT_EQ(r->document.curves[0].knots[1].p, Vec2(3, 0));
  EXPECT_EQ(r->document.curves[1].knots[0].p, Vec2(3, 0.5));
  EXPECT_EQ(r->document.curves[1].knots[0].t, 1);
  expectUniqueIds(r->document);
}

TEST(DocumentIoImport, QuadraticIsElevatedExactly) {
  const std::vector<Vec2> q{{0, 0}, {1, 2}, {2, 0}};
  const auto r = openInput(R"({"knots": [0, 1], "segments": [[[0,0],[1,2],[2,0]]]})");
  ASSERT_TRUE(r.ok()) << r.error().message;
  const Curve& c = r->document.curves[0];
  ASSERT_EQ(c.knots.size(), 2u);
  // Degree elevation: b1 = (q0 + 2 q1)/3 = (2/3, 4/3), b2 = (2 q1 + q2)/3 = (4/3, 4/3).
  constexpr double kTol = 1e-15;  // rounding of the elevation formulas (coordinates of size ~1)
  EXPECT_NEAR(c.knots[0].out.x, 2.0 / 3.0, kTol);
  EXPECT_NEAR(c.knots[0].out.y, 4.0 / 3.0, kTol);
  EXPECT_NEAR(c.knots[1].in.x, 4.0 / 3.0, kTol);
  EXPECT_NEAR(c.knots[1].in.y, 4.0 / 3.0, kTol);
  const std::vector<Vec2> cubic{c.knots[0].p, c.knots[0].out, c.knots[1].in, c.knots[1].p};
  for (int i = 0; i <= 100; ++i) {
    const double u = i / 100.0;
    const Vec2 a = cubicAt(cubic, u);
    const Vec2 b = quadraticAt(q, u);
    EXPECT_NEAR(a.x, b.x, 4 * kTol) << "u = " << u;
    EXPECT_NEAR(a.y, b.y, 4 * kTol) << "u = " << u;
  }
}

TEST(DocumentIoImport, DegreeAboveThreeIsRefusedByName) {
  const auto r = openInput(R"({"knots": [0, 1, 2], "segments": [[[0,0],[1,1],[2,1],[3,0]],
                                [[3,0],[4,1],[5,1],[6,0],[7,1],[8,0]]]})");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message, "segment 1 has degree 5; documents hold cubic segments (degree ≤ 3)");
}

TEST(DocumentIoImport, ThreeDimensionalSplineIsRefused) {
  const auto r = openInput(R"({"degree": 1, "knots": [0, 1], "control_points": [[0,0,0],[1,1,1]]})");
  ASSERT_FALSE(r.ok());
  EXPECT_CONTAINS(r.error().message, "3D");
}

TEST(DocumentIoImport, SplineErrorsComeThrough) {
  EXPECT_CONTAINS(openInput(R"({"degree": 3, "knots": [0, 1], "control_points": [[0,0],[1,1]]})").error().message,
                  "control_points has 2 points");
}

TEST(DocumentIoImport, ClosedSplineStaysClosed) {
  // A triangle of lines: every joint a corner.
  const auto r = openInput(R"({"degree": 1, "knots": [0, 1, 2, 3.5], "control_points": [[0,0],[1,0],[0,1],[0,0]],
                               "closed": true})");
  ASSERT_TRUE(r.ok()) << r.error().message;
  ASSERT_EQ(r->document.curves.size(), 1u);
  const Curve& c = r->document.curves[0];
  EXPECT_TRUE(c.closed);
  ASSERT_EQ(c.knots.size(), 3u);
  EXPECT_EQ(c.tClose, 3.5);
  EXPECT_EQ(c.knots[0].p, Vec2(0, 0));
  EXPECT_EQ(c.knots[2].p, Vec2(0, 1));
  for (const Knot& k : c.knots) EXPECT_EQ(k.mode, KnotMode::C0);
  EXPECT_NEAR(c.knots[0].in.y, 1.0 / 3.0, 1e-16);  // the closing line (0,1) -> (0,0) at two thirds
}

TEST(DocumentIoImport, ClosedSplineOfOneSegmentIsSplitIntoThree) {
  const std::vector<Vec2> b{{0, 0}, {3, 3}, {3, -3}, {0, 0}};
  const auto r = openInput(R"({"degree": 3, "knots": [0, 4], "control_points": [[0,0],[3,3],[3,-3],[0,0]],
                               "closed": true})");
  ASSERT_TRUE(r.ok()) << r.error().message;
  const Curve& c = r->document.curves[0];
  EXPECT_TRUE(c.closed);
  ASSERT_EQ(c.knots.size(), 3u);
  // [0,4] halves to [0,2] and [2,4]; then the first longest, [0,2], halves again: t = 0, 1, 2, t_close = 4.
  EXPECT_EQ(c.knots[0].t, 0);
  EXPECT_EQ(c.knots[1].t, 1);
  EXPECT_EQ(c.knots[2].t, 2);
  EXPECT_EQ(c.tClose, 4);
  EXPECT_EQ(c.knots[1].mode, KnotMode::C2);  // inside one polynomial piece
  EXPECT_EQ(c.knots[2].mode, KnotMode::C2);
  // The same shape: the new knots lie on the original at u = 1/4 and 1/2.
  EXPECT_NEAR(c.knots[1].p.x, cubicAt(b, 0.25).x, 1e-15);
  EXPECT_NEAR(c.knots[1].p.y, cubicAt(b, 0.25).y, 1e-15);
  EXPECT_NEAR(c.knots[2].p.x, cubicAt(b, 0.5).x, 1e-15);
  EXPECT_NEAR(c.knots[2].p.y, cubicAt(b, 0.5).y, 1e-15);
}

TEST(DocumentIoImport, ClosedSplineWithAGapWrapsAroundItsEnd) {
  // Pieces 0: A->B, 1: B'->C (gap at joint 1), 2: C->A (meets piece 0 across the closing joint). The run
  // 1, 2, 0 is one open curve; piece 0 moves by the period 3 to keep t increasing.
  const auto r = openInput(R"({"knots": [0, 1, 2, 3], "closed": true,
      "segments": [[[0,0],[1,0]], [[1,0.5],[1,1]], [[1,1],[0,0]]]})");
  ASSERT_TRUE(r.ok()) << r.error().message;
  ASSERT_EQ(r->document.curves.size(), 1u);
  const Curve& c = r->document.curves[0];
  EXPECT_FALSE(c.closed);
  ASSERT_EQ(c.knots.size(), 4u);
  EXPECT_EQ(c.knots[0].p, Vec2(1, 0.5));
  EXPECT_EQ(c.knots[1].p, Vec2(1, 1));
  EXPECT_EQ(c.knots[2].p, Vec2(0, 0));
  EXPECT_EQ(c.knots[3].p, Vec2(1, 0));
  EXPECT_EQ(c.knots[0].t, 1);
  EXPECT_EQ(c.knots[1].t, 2);
  EXPECT_EQ(c.knots[2].t, 3);
  EXPECT_EQ(c.knots[3].t, 4);
}

TEST(DocumentIoImport, ImportedDocumentSavesAndReadsBack) {
  const auto r =
      openInput(R"({"knots": [0, 1, 2], "segments": [[[0,0],[1,1],[2,1],[3,0]], [[3,0.5],[4,-1],[6,0],[7,2]]]})");
  ASSERT_TRUE(r.ok()) << r.error().message;
  const auto text = serializeDocument(r->document);
  ASSERT_TRUE(text.ok()) << text.error().message;
  EXPECT_EQ(*parseDocument(*text), r->document);
}

// ---- shipped examples ---------------------------------------------------------------------------------------

/// The mode classifyJoint measures, by FORMAT.md's rule.
KnotMode measuredMode(const JointReport& r) {
  if (r.C == 2) return KnotMode::C2;
  if (r.G == 2) return KnotMode::G2;
  if (r.C == 1) return KnotMode::C1;
  if (r.G == 1) return KnotMode::G1;
  return KnotMode::C0;
}

// Every example opens, has a caption and shows what it says: test_examples.cpp.

TEST(DocumentIoExamples, LectureExampleShowsEachModeExactly) {
  const fs::path file = fs::path(CONTINUUM_EXAMPLES_DIR) / "lecture-continuity.continuum.json";
  const std::string text = slurp(file);
  const auto d = parseDocument(text);
  ASSERT_TRUE(d.ok()) << d.error().message;
  // Written in the writer's own layout, so a save without edits changes no byte.
  EXPECT_EQ(*serializeDocument(*d), text);
  std::set<KnotMode> shown;
  for (const Curve& c : d->curves) {
    for (const JointReport& r : classifyJoints(toSpline(c))) {
      EXPECT_EQ(name(c.knots[r.index].mode), std::string(name(measuredMode(r))))
          << "curve " << c.id << ", knot " << r.index << ": C = " << r.C << ", G = " << r.G;
      shown.insert(c.knots[r.index].mode);
    }
  }
  EXPECT_EQ(shown, (std::set<KnotMode>{KnotMode::C0, KnotMode::G1, KnotMode::C1, KnotMode::G2, KnotMode::C2}));
}

TEST(DocumentIoFile, SaveWorksForANameNearTheSystemLimit) {
  // A 250-byte name: the temporary beside it must not exceed the 255-byte limit of a name (ENAMETOOLONG).
  TempDir dir;
  const fs::path path = dir.path() / (std::string(235, 'n') + ".continuum.json");
  ASSERT_EQ(path.filename().string().size(), 250u);
  const Status s = writeFileAtomic(path.string(), "{}");
  ASSERT_TRUE(s.ok()) << s.error().message;
  EXPECT_EQ(slurp(path), "{}");
  EXPECT_EQ(dir.entries(), std::vector<std::string>{path.filename().string()});
}

}  // namespace

TEST(DocumentIoIds, IdsUpTo2To53AreValidAndRoundTrip) {
  // 2^53 = 9007199254740992: every integer up to it is exactly a double, so a JSON reader anywhere keeps it.
  const std::string big = "9007199254740992";
  const auto d = parseDocument(docWith(replaced(kKnot0, R"("id": 5)", R"("id": )" + big) + ", " + kKnot1));
  ASSERT_TRUE(d.ok()) << d.error().message;
  EXPECT_EQ(d->curves[0].knots[0].id, std::int64_t{1} << 53);
  const auto text = serializeDocument(*d);
  ASSERT_TRUE(text.ok()) << text.error().message;
  EXPECT_NE(text->find(big), std::string::npos);
  EXPECT_EQ(parseDocument(*text).value(), *d);
  EXPECT_CONTAINS(refusal(docWith(replaced(kKnot0, R"("id": 5)", R"("id": 9007199254740993)") + ", " + kKnot1)), "id");
}

}  // namespace continuum::core
