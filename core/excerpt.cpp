#include "core/excerpt.hpp"

#include <cstdio>

namespace continuum::core {

namespace {

/// Byte `c` as it appears in a message: itself, or an escape of 2 or 4 characters for a control character.
std::string shown(char c) {
  const auto u = static_cast<unsigned char>(c);
  if (c == '\n') return "\\n";
  if (c == '\t') return "\\t";
  if (c == '\r') return "\\r";
  if (u < 0x20 || u == 0x7F) {
    char hex[5];
    std::snprintf(hex, sizeof hex, "\\x%02X", u);
    return hex;
  }
  return std::string(1, c);
}

bool continuationByte(char c) {
  return (static_cast<unsigned char>(c) & 0xC0) == 0x80;
}

}  // namespace

std::string excerpt(std::string_view text, std::size_t maxChars) {
  // The budget is on what is shown, escapes included, so that 60 control characters (240 bytes escaped)
  // cannot make a message long. `cutOut` is the length of `out` at the last byte that ends a UTF-8 sequence.
  std::string out;
  std::size_t cutOut = 0;
  std::size_t i = 0;
  for (; i < text.size(); ++i) {
    // The line breaks of Unicode beyond ASCII's (NEL U+0085, U+2028, U+2029) are escaped too: a message stays
    // one line.
    std::string piece;
    std::size_t extra = 0;
    const auto b = [&](std::size_t k) { return i + k < text.size() ? static_cast<unsigned char>(text[i + k]) : 0u; };
    if (b(0) == 0xC2 && b(1) == 0x85) {
      piece = "\\u0085";
      extra = 1;
    } else if (b(0) == 0xE2 && b(1) == 0x80 && (b(2) == 0xA8 || b(2) == 0xA9)) {
      piece = b(2) == 0xA8 ? "\\u2028" : "\\u2029";
      extra = 2;
    } else {
      piece = shown(text[i]);
    }
    if (out.size() + piece.size() > maxChars) break;
    out += piece;
    i += extra;
    if (i + 1 == text.size() || !continuationByte(text[i + 1])) cutOut = out.size();
  }
  if (i == text.size()) return out;
  out.resize(cutOut);  // Never inside a UTF-8 sequence.
  return out + "...(" + std::to_string(text.size()) + " bytes)";
}

}  // namespace continuum::core
