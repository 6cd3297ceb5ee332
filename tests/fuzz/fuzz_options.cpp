// libFuzzer target: the command-line readers. The input is split at NUL bytes into argv words (a word of
// a real argv holds any byte but NUL, newlines included) and given to cli::parseArgs with the options of
// the verbs, to the editor's parseEditorOptions, and word by word to cli::parseNumber,
// cli::parseByteCount, app::parseSize and app::parseView. Invariants: no crash and no exception; refusals
// are one short line; parseNumber accepts exactly the finite numbers of JSON's grammar and parseByteCount
// exactly its documented grammar (both decided here a second way); sizes are whole numbers in [1, 16384];
// views are four finite numbers within 1e15 with x0 < x1 and y0 < y1.
#include <cerrno>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "app/cli/args.hpp"
#include "app/options.hpp"
#include "tests/fuzz/fuzz_check.hpp"

namespace {

using namespace continuum;

constexpr std::size_t kMaxWords = 64;

/// FORMAT.md's byte count, independently: 1 to 18 decimal digits and an optional K, M or G, positive and
/// at most 2^62 bytes.
std::optional<std::size_t> referenceByteCount(const std::string& text) {
  unsigned __int128 value = 0;
  std::size_t digits = 0;
  while (digits < text.size() && text[digits] >= '0' && text[digits] <= '9') {
    value = value * 10 + static_cast<unsigned>(text[digits] - '0');
    ++digits;
  }
  if (digits == 0 || digits > 18) return std::nullopt;
  if (digits + 1 == text.size()) {
    const char unit = text.back();
    if (unit == 'K')
      value <<= 10;
    else if (unit == 'M')
      value <<= 20;
    else if (unit == 'G')
      value <<= 30;
    else
      return std::nullopt;
  } else if (digits != text.size()) {
    return std::nullopt;
  }
  if (value == 0 || value > (static_cast<unsigned __int128>(1) << 62)) return std::nullopt;
  return static_cast<std::size_t>(value);
}

/// The number grammar of the options, independently: JSON's, -?(digits[.[digits]]|.digits)([eE][+-]?digits)?
/// (no spaces, '+', hexadecimal, inf or nan). Whether the value is finite is not decided here.
bool numberSyntax(const std::string& text) {
  std::size_t i = 0;
  const auto digitsFrom = [&](std::size_t from) {
    std::size_t j = from;
    while (j < text.size() && text[j] >= '0' && text[j] <= '9') ++j;
    return j;
  };
  if (i < text.size() && text[i] == '-') ++i;
  std::size_t j = digitsFrom(i);
  bool any = j > i;
  i = j;
  if (i < text.size() && text[i] == '.') {
    j = digitsFrom(i + 1);
    any = any || j > i + 1;
    i = j;
  }
  if (!any) return false;
  if (i < text.size() && (text[i] == 'e' || text[i] == 'E')) {
    ++i;
    if (i < text.size() && (text[i] == '+' || text[i] == '-')) ++i;
    j = digitsFrom(i);
    if (j == i) return false;
    i = j;
  }
  return i == text.size();
}

void checkView(const core::WorldRect& v) {
  for (double x : {v.x0, v.y0, v.x1, v.y1}) fuzz::requireNumber(x, "view coordinate out of range");
  fuzz::require(v.x0 < v.x1 && v.y0 < v.y1, "view not ordered");
}

void checkSize(const render::Size& s) {
  fuzz::require(s.width >= 1 && s.width <= 16384 && s.height >= 1 && s.height <= 16384, "size out of range");
}

void checkWord(const std::string& word) {
  if (const auto x = cli::parseNumber(word)) {
    fuzz::require(!word.empty(), "parseNumber accepted the empty string");
    fuzz::require(std::isfinite(*x), "parseNumber accepted a non-finite number", word);
    fuzz::require(numberSyntax(word), "parseNumber accepted text outside its grammar", word);
  } else if (numberSyntax(word)) {
    errno = 0;
    const double v = std::strtod(word.c_str(), nullptr);
    fuzz::require(errno == ERANGE || !std::isfinite(v), "parseNumber refused a number of its grammar", word);
  }
  const auto bytes = cli::parseByteCount(word);
  const auto expected = referenceByteCount(word);
  fuzz::require(bytes == expected, "parseByteCount disagrees with its grammar", word);
  if (const auto size = app::parseSize(word)) {
    checkSize(*size);
  } else {
    fuzz::requireMessage(size.error().message);
  }
  if (const auto view = app::parseView(word)) {
    checkView(*view);
  } else {
    fuzz::requireMessage(view.error().message);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::vector<std::string> words(1);
  for (std::size_t i = 0; i < size; ++i) {
    if (data[i] == 0) {
      if (words.size() == kMaxWords) break;
      words.emplace_back();
    } else {
      words.back().push_back(static_cast<char>(data[i]));
    }
  }
  if (size == 0) words.clear();
  return fuzz::run([&] {
    // The union of the verbs' options (check, fit, bench, render), so that every path of parseArgs is reached.
    static const std::set<std::string> valued = {"tol", "param", "end", "max-input", "o", "size", "view", "jobs"};
    static const std::set<std::string> switches = {"closed", "open", "comb", "knots", "polygon"};
    const auto parsed = cli::parseArgs(words, valued, switches);
    if (parsed.ok()) {
      for (const auto& [name, value] : parsed->everyValue) {
        fuzz::require(valued.count(name) == 1, "a value for an option that takes none", name);
        fuzz::require(parsed->value(name).has_value(), "a given option has no value", name);
      }
      for (const auto& flag : parsed->flags) fuzz::require(switches.count(flag) == 1, "an unknown flag accepted", flag);
    } else {
      fuzz::requireMessage(parsed.error().message);
    }

    const auto editor = app::parseEditorOptions(words);
    if (editor.ok()) {
      checkSize(editor->size);
      if (editor->view) checkView(*editor->view);
      fuzz::require(editor->offscreenFrames >= 1 && editor->offscreenFrames <= 1000, "frames out of range");
    } else {
      fuzz::requireMessage(editor.error().message);
    }

    for (const auto& word : words) checkWord(word);
  });
}
