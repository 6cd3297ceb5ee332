// Excerpts of what a user gave inside a one-line message: error messages name the offending text without
// echoing all of it, whatever it holds. Must never include GL, GLFW, glad or ImGui headers.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace continuum::core {

/// The most characters of a value a message shows.
inline constexpr std::size_t kMaxQuotedChars = 60;
/// The most characters of a file's path a message shows (paths are longer than values and still short).
inline constexpr std::size_t kMaxPathChars = 120;

/// `text` fit for a one-line message: control characters (newlines, tabs, NUL) written as \n, \t, \xHH, and
/// cut to at most kMaxQuotedChars bytes as shown, escapes included (never inside a UTF-8 sequence), with "..."
/// and the full length appended when longer ("1111...(200000000 bytes)"). Not quoted itself: callers add the
/// quotes they want.
std::string excerpt(std::string_view text, std::size_t maxChars = kMaxQuotedChars);

}  // namespace continuum::core
