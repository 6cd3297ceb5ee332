// Hostile JSON for every reader of core/io: nesting far beyond any real input, duplicate keys, NUL bytes,
// and values too long to echo. Each is refused with one short line that names what is wrong; none may
// crash, recurse per level or copy the whole offending value into the message.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "core/excerpt.hpp"
#include "core/io/document_io.hpp"
#include "core/io/fit_io.hpp"
#include "core/io/spline_io.hpp"

namespace {

using namespace continuum::core;

/// The message of each reader for `text`; every reader must refuse it.
std::vector<std::string> refusals(const std::string& text) {
  std::vector<std::string> messages;
  auto add = [&](const auto& result) {
    EXPECT_FALSE(result.ok());
    messages.push_back(result.ok() ? std::string("(accepted)") : result.error().message);
  };
  add(parseDocument(text));
  add(parseSpline(text));
  add(parseFitInput(text));
  add(openInput(text));
  return messages;
}

void expectShortLine(const std::string& message) {
  EXPECT_LT(message.size(), 300u) << message.substr(0, 400);
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
}

TEST(JsonHostile, DeepNestingIsRefusedByEveryReader) {
  const std::string deep = std::string(100000, '[') + std::string(100000, ']');
  for (const std::string& m : refusals(deep)) {
    EXPECT_EQ(m, "not valid JSON: too deeply nested (more than 64 levels of arrays and objects)");
  }
  EXPECT_EQ(detectInputKind(deep), InputKind::Unknown);
  // Inside a real document, deep in a knot's field: the same refusal, not a message quoting the value.
  const std::string inKnot = R"({"format": "continuum-document", "version": 1, "curves": [{"id": 1, "kind": "handles",
    "knots": [{"id": 2, "p": )" +
                             std::string(70000, '[') + std::string(70000, ']') + "}]}]}";
  EXPECT_EQ(parseDocument(inKnot).error().message,
            "not valid JSON: too deeply nested (more than 64 levels of arrays and objects)");
  // 64 levels are read (and then refused for what they are, not for their depth).
  const std::string sixtyFour = std::string(64, '[') + std::string(64, ']');
  for (const std::string& m : refusals(sixtyFour)) EXPECT_EQ(m.find("nested"), std::string::npos) << m;
  const std::string sixtyFive = "{\"a\": " + std::string(64, '[') + std::string(64, ']') + "}";
  for (const std::string& m : refusals(sixtyFive)) EXPECT_NE(m.find("too deeply nested"), std::string::npos) << m;
}

TEST(JsonHostile, DuplicateKeysAreRefusedByName) {
  const std::string spline = R"({"degree": 1, "knots": [0, 1], "control_points": [[0, 0], [1, 0]], "degree": 3})";
  EXPECT_EQ(parseSpline(spline).error().message,
            "not valid JSON: duplicate key \"degree\" in an object (each key may appear once)");
  const std::string inner = R"({"points": [[0, 0], [1, 1]], "end": "natural", "knots": [0, 1],
    "start_tangent": [1, 0], "end": "bessel"})";
  EXPECT_EQ(parseFitInput(inner).error().message,
            "not valid JSON: duplicate key \"end\" in an object (each key may appear once)");
  // The same key in two different objects is fine.
  EXPECT_TRUE(
      parseSpline(R"({"degree": 1, "knots": [0, 1], "control_points": [[0, 0], [1, 0]], "x": {"degree": 2}})").ok());
}

TEST(JsonHostile, TextAfterANulByteIsNotIgnored) {
  std::string text = R"({"degree": 1, "knots": [0, 1], "control_points": [[0, 0], [1, 0]]})";
  text += std::string(1, '\0') + "garbage";
  for (const std::string& m : refusals(text)) EXPECT_EQ(m, "not valid JSON: a NUL byte at line 1, column 67");
  const std::string second = "{\n\"degree\"\0: 1}";
  EXPECT_EQ(parseSpline(std::string(second.data(), 15)).error().message,
            "not valid JSON: a NUL byte at line 2, column 9");
}

TEST(JsonHostile, LongValuesAreQuotedBriefly) {
  const std::string digits(300'000, '7');
  for (const std::string& m : refusals("[" + digits + "e999]")) {
    expectShortLine(m);
    EXPECT_NE(m.find("7777"), std::string::npos) << m;  // An excerpt of the value, with its length.
    EXPECT_NE(m.find("bytes)"), std::string::npos) << m;
  }
  for (const std::string& m : refusals(digits + "x")) expectShortLine(m);
  // A field of the wrong type holding a huge array or a long string with a newline.
  std::string longString = "\"";
  longString.append(100000, 'a');
  longString += "\\nsecond line\"";
  std::string hugeArray = "[0";
  for (int i = 0; i < 200'000; ++i) hugeArray += ",0";
  hugeArray += "]";
  for (const std::string& value : {std::string("[[[[[[1]]]]]]"), longString, hugeArray}) {
    const std::string m =
        parseSpline(R"({"degree": )" + value + R"(, "knots": [0, 1], "control_points": [[0, 0], [1, 0]]})")
            .error()
            .message;
    expectShortLine(m);
    EXPECT_NE(m.find("degree"), std::string::npos) << m;
  }
}

TEST(JsonHostile, ExcerptCutsAndEscapes) {
  EXPECT_EQ(excerpt("plain"), "plain");
  EXPECT_EQ(excerpt("a\nb\tc\rd"), "a\\nb\\tc\\rd");
  EXPECT_EQ(excerpt(std::string("x\0y", 3)), "x\\x00y");
  const std::string long70(70, 'z');
  EXPECT_EQ(excerpt(long70), std::string(60, 'z') + "...(70 bytes)");
  // Never cut inside a UTF-8 sequence: 59 ASCII bytes, then a two-byte κ straddling byte 60.
  const std::string kappa = std::string(59, 'k') + "\xCE\xBA" + std::string(10, 'k');
  EXPECT_EQ(excerpt(kappa), std::string(59, 'k') + "...(71 bytes)");
  // The budget counts what is shown: 70 control bytes are 15 escapes of 4 characters (60), then the cut.
  std::string escapes;
  for (int i = 0; i < 15; ++i) escapes += "\\x01";
  EXPECT_EQ(excerpt(std::string(70, '\x01')), escapes + "...(70 bytes)");
}

TEST(JsonHostile, AnOverflowingNumberIsPlacedAtTheNumberNotAtAnEqualString) {
  // "1e400" first appears inside a string (column 11 of line 1); the number is on line 2, column 22.
  const std::string text = "{\"note\": \"1e400\",\n \"points\": [[0, 0], [1e400, 1]]}";
  const auto r = parseFitInput(text);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("at line 2, column 22"), std::string::npos) << r.error().message;
}

}  // namespace
