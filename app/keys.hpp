// Key codes the editor reads from ImGui's io.KeysDown[] (ImGui 1.86 leaves their meaning to the platform), and
// the names keys have in the help overlay and in `continuum replay` scripts ("Shift+G", "Ctrl+Shift+Z",
// "Delete", "F5", "`"). The editor only sees this table, so it stays free of GLFW; every path (window,
// offscreen, replay) fills io.KeysDown and queues presses with the same codes. Includes no GLFW header.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

struct ImGuiIO;

namespace continuum::app {

/// Modifier keys held with a key press or a pointer event.
struct KeyMods {
  bool shift = false;
  bool ctrl = false;
  bool alt = false;
  bool super = false;
  bool operator==(const KeyMods&) const = default;
};

struct KeyCodes {
  int space, escape, home, f5, q, digit0, digit1;
  int grave;  ///< Backtick: held, it makes a handle drag free (the no-Alt alternative).
  /// Every key the editor names, as (code, name): "A" ... "Z", "0" ... "9", "Escape", "Enter", "Tab",
  /// "Backspace", "Delete", "Left", "Right", "Up", "Down", "Home", "End", "PageUp", "PageDown", "Space", "F1" ...
  /// "F12", "`".
  std::vector<std::pair<int, std::string>> names;

  /// The name of a code; "" for a key the editor has no name for.
  std::string_view name(int code) const;
  /// The code of a name (exact spelling, letters upper case); none when unknown.
  std::optional<int> code(std::string_view name) const;
};

/// One key press (or auto-repeat) as the platform reported it, with a KeyCodes code. Presses are queued
/// rather than read from io.KeysDown, because ImGui 1.86 loses a press and release within one frame.
struct KeyPress {
  int key = 0;
  KeyMods mods;
  bool repeat = false;
};

/// "Ctrl+Shift+Z" -> the press (modifiers in any order, `+`-joined, each once; the key last). A lone "+" is
/// not a key name here. Errors name what is wrong ("unknown key 'Foo'").
std::optional<KeyPress> parseChord(const KeyCodes& codes, std::string_view chord, std::string* error = nullptr);
/// The press as the help overlay spells it: modifiers in the order Ctrl, Alt, Super, Shift, then the key.
std::string chordName(const KeyCodes& codes, const KeyPress& press);

/// GLFW's key codes (what ImGui's GLFW backend writes into io.KeysDown).
KeyCodes glfwKeyCodes();

/// GLFW's modifier bits (GLFW_MOD_*) as KeyMods.
KeyMods glfwKeyMods(int mods);

/// Sets io.KeyMap to GLFW's codes, as ImGui's GLFW backend does, for paths that feed input themselves.
void setGlfwKeyMap(ImGuiIO& io);

}  // namespace continuum::app
