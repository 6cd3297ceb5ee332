// Invariant checks shared by the libFuzzer targets: a broken invariant prints one line saying which and
// stops the process with __builtin_trap, so that libFuzzer records the input as a crash.
#pragma once

#include <cmath>
#include <cstdio>
#include <exception>
#include <string>
#include <string_view>

namespace continuum::fuzz {

/// The longest error message a reader may return (bytes); a message names what is wrong, it does not
/// echo the input.
inline constexpr std::size_t kMaxMessageBytes = 300;
/// FORMAT.md "Numbers": every accepted number is finite with |x| <= 1e15.
inline constexpr double kMaxMagnitude = 1e15;

[[noreturn]] inline void broken(const char* what, std::string_view detail = {}) {
  std::fprintf(stderr, "fuzz invariant broken: %s: %.*s\n", what,
               static_cast<int>(detail.size() > 400 ? 400 : detail.size()), detail.data());
  __builtin_trap();
}

inline void require(bool condition, const char* what, std::string_view detail = {}) {
  if (!condition) broken(what, detail);
}

/// An error message as users see it: not empty, one line (no control characters at all), short.
inline void requireMessage(const std::string& message) {
  require(!message.empty(), "empty error message");
  require(message.size() < kMaxMessageBytes, "error message of 300 bytes or more", message);
  for (char c : message)
    require(static_cast<unsigned char>(c) >= 0x20 && c != 0x7f, "control character in message", message);
}

/// A number a reader accepted.
inline void requireNumber(double x, const char* what) {
  require(std::isfinite(x) && std::abs(x) <= kMaxMagnitude, what, std::to_string(x));
}

/// Runs one fuzz input, turning an exception that escapes it into a reported crash.
template <class F>
int run(F&& body) {
  try {
    body();
  } catch (const std::exception& e) {
    broken("exception escaped", e.what());
  } catch (...) {
    broken("exception escaped", "(not a std::exception)");
  }
  return 0;
}

}  // namespace continuum::fuzz
