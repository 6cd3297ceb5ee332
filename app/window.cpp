#include "app/window.hpp"

#include <algorithm>
#include <iostream>
#include <vector>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <imgui.h>

#include "app/editor.hpp"
#include "app/editor_frame.hpp"
#include "app/imgui_session.hpp"
#include "app/keys.hpp"
#include "app/recent_files.hpp"
#include "render/context.hpp"
#include "render/renderer.hpp"

namespace continuum::app {

namespace {

// Input seen by our GLFW callbacks. They are installed before ImGui's backend, which chains to them.
struct WindowInput {
  std::vector<KeyPress> presses;
  Editor* editor = nullptr;  // Files dropped on the window open in it.
  int activeFrames = 0;      // Frames still to render without waiting for events (ImGui settles hover etc.).
};

constexpr int kFramesAfterInput = 3;
constexpr double kIdleWaitSeconds = 0.5;  // Redraws at least this often (messages time out).

WindowInput& inputOf(GLFWwindow* window) {
  return *static_cast<WindowInput*>(glfwGetWindowUserPointer(window));
}

void markActive(GLFWwindow* window) {
  inputOf(window).activeFrames = kFramesAfterInput;
}

void installCallbacks(GLFWwindow* window) {
  glfwSetKeyCallback(window, [](GLFWwindow* w, int key, int /*scancode*/, int action, int mods) {
    if (action == GLFW_PRESS || action == GLFW_REPEAT) {
      inputOf(w).presses.push_back({key, glfwKeyMods(mods), action == GLFW_REPEAT});
    }
    markActive(w);
  });
  glfwSetCharCallback(window, [](GLFWwindow* w, unsigned int) { markActive(w); });
  glfwSetMouseButtonCallback(window, [](GLFWwindow* w, int, int, int) { markActive(w); });
  glfwSetScrollCallback(window, [](GLFWwindow* w, double, double) { markActive(w); });
  glfwSetCursorPosCallback(window, [](GLFWwindow* w, double, double) { markActive(w); });
  glfwSetCursorEnterCallback(window, [](GLFWwindow* w, int) { markActive(w); });
  glfwSetWindowFocusCallback(window, [](GLFWwindow* w, int) { markActive(w); });
  glfwSetWindowRefreshCallback(window, [](GLFWwindow* w) { markActive(w); });
  glfwSetFramebufferSizeCallback(window, [](GLFWwindow* w, int, int) { markActive(w); });
  // A file dropped on the window opens (the first, when several are dropped), asking first about unsaved
  // changes.
  glfwSetDropCallback(window, [](GLFWwindow* w, int count, const char** paths) {
    if (count > 0 && inputOf(w).editor) inputOf(w).editor->requestOpen(paths[0]);
    markActive(w);
  });
}

}  // namespace

int runWindow(const EditorOptions& options, std::istream& in, std::ostream& err) {
  render::WindowOptions windowOptions;
  windowOptions.size = options.size;
  auto context = render::GlfwContext::create(windowOptions);
  if (!context) {
    err << "continuum: " << context.error().message << " (no display? `continuum render` draws documents headless)\n";
    return 1;
  }
  render::GlfwContext& window = **context;

  // UI scale: the monitor's content scale (e.g. 2 on a 192-dpi screen) over the framebuffer's own scale
  // (macOS and Wayland already enlarge the framebuffer rather than the window coordinates).
  const render::Size fb = window.framebufferSize();
  const render::Size ws = window.windowSize();
  const float framebufferScale = ws.width > 0 ? std::max(1.0f, static_cast<float>(fb.width) / ws.width) : 1.0f;
  const float uiScale = options.uiScale.value_or(std::max(1.0f, window.contentScale() / framebufferScale));

  WindowInput input;
  glfwSetWindowUserPointer(window.window(), &input);
  installCallbacks(window.window());

  {
    ImGuiSession session(UiMetrics{uiScale}, framebufferScale);
    if (!ImGui_ImplGlfw_InitForOpenGL(window.window(), true)) {
      err << "continuum: ImGui's GLFW backend could not start\n";
      return 1;
    }
    if (auto ready = session.initRenderer(); !ready) {
      err << "continuum: " << ready.error().message << "\n";
      ImGui_ImplGlfw_Shutdown();
      return 1;
    }
    // The canvas's renderer, on the window's context (current since GlfwContext::create).
    auto renderer = render::Renderer::create();
    if (!renderer) {
      err << "continuum: the scene renderer could not start: " << renderer.error().message << "\n";
      session.shutdownRenderer();
      ImGui_ImplGlfw_Shutdown();
      return 1;
    }
    Editor editor(session.metrics(), glfwKeyCodes());
    if (options.theme) {
      session.setStyle(session.metrics().scale, *options.theme);
      editor.setMetrics(session.metrics(), session.theme());
    }
    RecentFiles recent = RecentFiles::fromEnvironment();
    editor.setRecentFiles(&recent);
    input.editor = &editor;
    if (session.fontPath().empty()) editor.post("No TTF font found: text uses ImGui's small font", Severity::Warning);
    startEditor(editor, options, in, err);
    std::string title;

    while (!editor.quitRequested()) {
      // The window's close button asks as Ctrl+Q does when there are unsaved changes.
      if (glfwWindowShouldClose(window.window())) {
        glfwSetWindowShouldClose(window.window(), GLFW_FALSE);
        editor.requestQuit();
        if (editor.quitRequested()) break;
      }
      if (input.activeFrames > 0 || editor.interacting()) {
        glfwPollEvents();
      } else {
        glfwWaitEventsTimeout(kIdleWaitSeconds);
      }
      input.activeFrames = std::max(0, input.activeFrames - 1);
      for (const KeyPress& press : input.presses) editor.keyPressed(press);
      input.presses.clear();

      // ImGui's GLFW backend sets io.DisplaySize (screen coordinates) and io.DisplayFramebufferScale
      // (framebuffer pixels per screen coordinate, > 1 on a high-dpi framebuffer), read by runEditorFrame.
      applyStyleRequest(editor, session);
      ImGui_ImplGlfw_NewFrame();
      (void)runEditorFrame(editor, **renderer, window.framebufferSize());  // A failure is posted to the editor.
      window.present();
      if (editor.title() != title) {
        title = editor.title();
        window.setTitle(title);
      }
    }
    renderer->reset();
    session.shutdownRenderer();
    ImGui_ImplGlfw_Shutdown();
  }
  input.editor = nullptr;
  glfwSetWindowUserPointer(window.window(), nullptr);
  return 0;
}

}  // namespace continuum::app
