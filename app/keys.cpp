// GLFW's key codes; GLFW's header is included for its constants only.
#include "app/keys.hpp"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>

namespace continuum::app {

std::string_view KeyCodes::name(int code) const {
  for (const auto& [c, n] : names)
    if (c == code) return n;
  return {};
}

std::optional<int> KeyCodes::code(std::string_view name) const {
  for (const auto& [c, n] : names)
    if (n == name) return c;
  return std::nullopt;
}

std::optional<KeyPress> parseChord(const KeyCodes& codes, std::string_view chord, std::string* error) {
  auto fail = [&](std::string message) -> std::optional<KeyPress> {
    if (error != nullptr) *error = std::move(message);
    return std::nullopt;
  };
  KeyPress press;
  std::string_view rest = chord;
  // Every '+' but a trailing one separates a modifier ("Ctrl++" would be Ctrl with the key '+', which the
  // editor reads as a typed character instead, so it is not a name here).
  for (std::size_t plus = rest.find('+'); plus != std::string_view::npos && plus + 1 < rest.size();
       plus = rest.find('+')) {
    const std::string_view mod = rest.substr(0, plus);
    bool* flag = mod == "Shift"   ? &press.mods.shift
                 : mod == "Ctrl"  ? &press.mods.ctrl
                 : mod == "Alt"   ? &press.mods.alt
                 : mod == "Super" ? &press.mods.super
                                  : nullptr;
    if (flag == nullptr) {
      std::string message = "unknown modifier '";
      message += mod;
      return fail(message + "' (Shift, Ctrl, Alt or Super)");
    }
    if (*flag) {
      std::string message = "modifier ";
      message += mod;
      return fail(message + " given twice");
    }
    *flag = true;
    rest.remove_prefix(plus + 1);
  }
  std::string key(rest);
  if (key.size() == 1 && key[0] >= 'a' && key[0] <= 'z') key[0] = static_cast<char>(key[0] - 'a' + 'A');
  const std::optional<int> code = codes.code(key);
  if (!code) {
    std::string message = "unknown key '";
    message += rest;
    return fail(message + "'");
  }
  press.key = *code;
  return press;
}

std::string chordName(const KeyCodes& codes, const KeyPress& press) {
  std::string s;
  if (press.mods.ctrl) s += "Ctrl+";
  if (press.mods.alt) s += "Alt+";
  if (press.mods.super) s += "Super+";
  if (press.mods.shift) s += "Shift+";
  const std::string_view name = codes.name(press.key);
  s += name.empty() ? std::string_view("?") : name;
  return s;
}

KeyCodes glfwKeyCodes() {
  KeyCodes k{GLFW_KEY_SPACE, GLFW_KEY_ESCAPE, GLFW_KEY_HOME,         GLFW_KEY_F5, GLFW_KEY_Q,
             GLFW_KEY_0,     GLFW_KEY_1,      GLFW_KEY_GRAVE_ACCENT, {}};
  for (int c = GLFW_KEY_A; c <= GLFW_KEY_Z; ++c) k.names.emplace_back(c, std::string(1, char('A' + c - GLFW_KEY_A)));
  for (int c = GLFW_KEY_0; c <= GLFW_KEY_9; ++c) k.names.emplace_back(c, std::string(1, char('0' + c - GLFW_KEY_0)));
  for (int f = 1; f <= 12; ++f) {
    std::string name = "F";
    name += std::to_string(f);
    k.names.emplace_back(GLFW_KEY_F1 + f - 1, std::move(name));
  }
  const std::pair<int, const char*> named[] = {{GLFW_KEY_ESCAPE, "Escape"},  {GLFW_KEY_ENTER, "Enter"},
                                               {GLFW_KEY_TAB, "Tab"},        {GLFW_KEY_BACKSPACE, "Backspace"},
                                               {GLFW_KEY_DELETE, "Delete"},  {GLFW_KEY_LEFT, "Left"},
                                               {GLFW_KEY_RIGHT, "Right"},    {GLFW_KEY_UP, "Up"},
                                               {GLFW_KEY_DOWN, "Down"},      {GLFW_KEY_HOME, "Home"},
                                               {GLFW_KEY_END, "End"},        {GLFW_KEY_SPACE, "Space"},
                                               {GLFW_KEY_PAGE_UP, "PageUp"}, {GLFW_KEY_PAGE_DOWN, "PageDown"},
                                               {GLFW_KEY_GRAVE_ACCENT, "`"}};
  for (const auto& [c, n] : named) k.names.emplace_back(c, n);
  return k;
}

KeyMods glfwKeyMods(int mods) {
  return {(mods & GLFW_MOD_SHIFT) != 0, (mods & GLFW_MOD_CONTROL) != 0, (mods & GLFW_MOD_ALT) != 0,
          (mods & GLFW_MOD_SUPER) != 0};
}

void setGlfwKeyMap(ImGuiIO& io) {
  io.KeyMap[ImGuiKey_Tab] = GLFW_KEY_TAB;
  io.KeyMap[ImGuiKey_LeftArrow] = GLFW_KEY_LEFT;
  io.KeyMap[ImGuiKey_RightArrow] = GLFW_KEY_RIGHT;
  io.KeyMap[ImGuiKey_UpArrow] = GLFW_KEY_UP;
  io.KeyMap[ImGuiKey_DownArrow] = GLFW_KEY_DOWN;
  io.KeyMap[ImGuiKey_PageUp] = GLFW_KEY_PAGE_UP;
  io.KeyMap[ImGuiKey_PageDown] = GLFW_KEY_PAGE_DOWN;
  io.KeyMap[ImGuiKey_Home] = GLFW_KEY_HOME;
  io.KeyMap[ImGuiKey_End] = GLFW_KEY_END;
  io.KeyMap[ImGuiKey_Insert] = GLFW_KEY_INSERT;
  io.KeyMap[ImGuiKey_Delete] = GLFW_KEY_DELETE;
  io.KeyMap[ImGuiKey_Backspace] = GLFW_KEY_BACKSPACE;
  io.KeyMap[ImGuiKey_Space] = GLFW_KEY_SPACE;
  io.KeyMap[ImGuiKey_Enter] = GLFW_KEY_ENTER;
  io.KeyMap[ImGuiKey_Escape] = GLFW_KEY_ESCAPE;
  io.KeyMap[ImGuiKey_KeyPadEnter] = GLFW_KEY_KP_ENTER;
  io.KeyMap[ImGuiKey_A] = GLFW_KEY_A;
  io.KeyMap[ImGuiKey_C] = GLFW_KEY_C;
  io.KeyMap[ImGuiKey_V] = GLFW_KEY_V;
  io.KeyMap[ImGuiKey_X] = GLFW_KEY_X;
  io.KeyMap[ImGuiKey_Y] = GLFW_KEY_Y;
  io.KeyMap[ImGuiKey_Z] = GLFW_KEY_Z;
}

}  // namespace continuum::app
