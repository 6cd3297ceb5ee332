// Key codes the editor reads from ImGui's io.KeysDown[] (ImGui 1.86 leaves their meaning to the platform).
// The editor only sees this table, so it stays free of GLFW; every path (window and offscreen) fills
// io.KeysDown with the same codes. Includes no GLFW header.
#pragma once

struct ImGuiIO;

namespace continuum::app {

struct KeyCodes {
  int space, escape, home, f5, q, digit0, digit1;
};

/// Modifier keys held with a key press.
struct KeyMods {
  bool shift = false;
  bool ctrl = false;
  bool alt = false;
  bool super = false;
};

/// One key press (or auto-repeat) as the platform reported it, with a KeyCodes code. Presses are queued
/// rather than read from io.KeysDown, because ImGui 1.86 loses a press and release within one frame.
struct KeyPress {
  int key = 0;
  KeyMods mods;
  bool repeat = false;
};

/// GLFW's key codes (what ImGui's GLFW backend writes into io.KeysDown).
KeyCodes glfwKeyCodes();

/// GLFW's modifier bits (GLFW_MOD_*) as KeyMods.
KeyMods glfwKeyMods(int mods);

/// Sets io.KeyMap to GLFW's codes, as ImGui's GLFW backend does, for paths that feed input themselves.
void setGlfwKeyMap(ImGuiIO& io);

}  // namespace continuum::app
