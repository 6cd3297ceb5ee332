// Reading `continuum replay` event scripts (FORMAT.md "continuum replay"): the window, the view, and the
// scripted events, validated field by field. JSON stays inside the .cpp. What a key name means is the app's
// business (app/keys.hpp); this reader checks only that it is a non-empty string.
// Must never include GL, GLFW, glad or ImGui headers.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/document.hpp"
#include "core/result.hpp"

namespace continuum::core {

inline constexpr int kEventsVersion = 1;
/// Largest window side a script may ask for (as the editor's --size).
inline constexpr int kMaxScriptWindowSide = 16384;
/// Longest `wait` (seconds).
inline constexpr double kMaxScriptWait = 3600.0;

struct ScriptEvent {
  enum class Kind { Down, Move, Up, Key, Text, Wheel, Wait, Shot };
  Kind kind = Kind::Move;
  Vec2 position{0.0};  ///< Down, Move, Up, Wheel: window pixels, x right, y down.
  int button = 0;      ///< 0 left, 1 right, 2 middle (ImGui's numbering).
  bool shift = false, ctrl = false, alt = false, super = false;  ///< `mods`, for this event only.
  std::string text;           ///< Key: the key's name; Text: the characters (UTF-8); Shot: the file name.
  double dx = 0.0, dy = 0.0;  ///< Wheel notches.
  double seconds = 0.0;       ///< Wait.
};

struct EventScript {
  std::optional<int> width, height;  ///< `size`.
  std::optional<WorldRect> view;
  bool presentation = false;
  std::vector<ScriptEvent> events;
};

/// Parses a script. Refusals name the event's index ("event 3: unknown event (expected one of down, move,
/// up, key, text, wheel, wait, shot)"): another format, a newer version, a malformed field, an event with
/// none or two of the event keys, a button or modifier that does not exist, a shot name that is not a plain
/// file name (empty, with '/', or "." or "..").
Result<EventScript> parseEventScript(std::string_view json);

}  // namespace continuum::core
