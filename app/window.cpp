#include "app/window.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <imgui.h>

#include "app/editor.hpp"
#include "app/editor_frame.hpp"
#include "app/imgui_session.hpp"
#include "app/keys.hpp"
#include "app/naive_canvas.hpp"
#include "app/recent_files.hpp"
#include "core/io/file.hpp"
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
  // Files dropped on the window: Editor::dropFiles opens the first, asking first about unsaved changes.
  glfwSetDropCallback(window, [](GLFWwindow* w, int count, const char** paths) {
    if (count > 0 && inputOf(w).editor) inputOf(w).editor->dropFiles(std::vector<std::string>(paths, paths + count));
    markActive(w);
  });
}

// ---- The frame log (--frame-log) ----

using Clock = std::chrono::steady_clock;

double millisecondsBetween(Clock::time_point from, Clock::time_point to) {
  return std::chrono::duration<double, std::milli>(to - from).count();
}

/// CPU time of the whole process (every thread: the GL driver's too), milliseconds.
double processCpuMilliseconds() {
  return 1e3 * static_cast<double>(std::clock()) / CLOCKS_PER_SEC;
}

/// One frame of the loop: when it started (milliseconds since the loop did, and of process CPU time) and how
/// long its parts took.
struct FrameRecord {
  double start = 0.0, cpuStart = 0.0;
  double events = 0.0, work = 0.0, swap = 0.0;  ///< Waiting for or polling events, the CPU work, the swap.
  FrameStages stages;                           ///< The work's main parts (seconds).
  bool dragging = false;                        ///< A drag was in progress at the end of the frame's work.
};

/// One line per frame; a frame's time runs from its start to the next frame's start (the last one's to
/// `end` and `cpuEnd`, when the loop ended).
std::string frameLogText(const std::vector<FrameRecord>& frames, double end, double cpuEnd, bool naive) {
  std::string text = "# continuum frame log: canvas ";
  text += naive ? "naive" : "renderer";
  text += ", swap interval 0; times in milliseconds\n";
  text += "# frame start_ms frame_ms cpu_ms events_ms work_ms ui_ms canvas_ms imgui_ms swap_ms dragging\n";
  char line[256];
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const FrameRecord& f = frames[i];
    const double next = i + 1 < frames.size() ? frames[i + 1].start : end;
    const double cpuNext = i + 1 < frames.size() ? frames[i + 1].cpuStart : cpuEnd;
    std::snprintf(line, sizeof line, "%zu %.3f %.3f %.3f %.3f %.3f %.3f %.3f %.3f %.3f %d\n", i, f.start,
                  next - f.start, cpuNext - f.cpuStart, f.events, f.work, 1e3 * f.stages.ui, 1e3 * f.stages.canvas,
                  1e3 * f.stages.imgui, f.swap, f.dragging ? 1 : 0);
    text += line;
  }
  return text;
}

}  // namespace

int runWindow(const EditorOptions& options, std::istream& in, std::ostream& err) {
  render::WindowOptions windowOptions;
  windowOptions.size = options.size;
  // Measuring frames: the swap must not wait for the display's refresh (GlfwContext: glfwSwapInterval(0)).
  if (options.frameLog) windowOptions.vsync = false;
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
  int code = 0;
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
    std::unique_ptr<NaiveCanvas> naive;
    if (options.naiveCanvas) naive = std::make_unique<NaiveCanvas>();
    std::vector<FrameRecord> frames;
    const Clock::time_point loopStart = Clock::now();

    while (!editor.quitRequested()) {
      FrameRecord record;
      const Clock::time_point frameStart = Clock::now();
      record.start = millisecondsBetween(loopStart, frameStart);
      record.cpuStart = processCpuMilliseconds();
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
      const Clock::time_point workStart = Clock::now();
      record.events = millisecondsBetween(frameStart, workStart);
      input.activeFrames = std::max(0, input.activeFrames - 1);
      for (const KeyPress& press : input.presses) editor.keyPressed(press);
      input.presses.clear();

      // ImGui's GLFW backend sets io.DisplaySize (screen coordinates) and io.DisplayFramebufferScale
      // (framebuffer pixels per screen coordinate, > 1 on a high-dpi framebuffer), read by runEditorFrame.
      applyStyleRequest(editor, session);
      ImGui_ImplGlfw_NewFrame();
      // A failure is posted to the editor.
      (void)runEditorFrame(editor, **renderer, window.framebufferSize(), naive.get(), &record.stages);
      const Clock::time_point swapStart = Clock::now();
      record.work = millisecondsBetween(workStart, swapStart);
      record.dragging = editor.controller().dragging();
      window.present();
      record.swap = millisecondsBetween(swapStart, Clock::now());
      if (options.frameLog) frames.push_back(record);
      if (editor.title() != title) {
        title = editor.title();
        window.setTitle(title);
      }
    }
    const double loopEnd = millisecondsBetween(loopStart, Clock::now()), cpuEnd = processCpuMilliseconds();
    naive.reset();
    renderer->reset();
    session.shutdownRenderer();
    ImGui_ImplGlfw_Shutdown();
    if (options.frameLog) {
      if (auto written =
              core::writeFileAtomic(*options.frameLog, frameLogText(frames, loopEnd, cpuEnd, options.naiveCanvas));
          !written) {
        err << "continuum: the frame log cannot be written: " << written.error().message << "\n";
        code = 1;
      }
    }
  }
  input.editor = nullptr;
  glfwSetWindowUserPointer(window.window(), nullptr);
  return code;
}

}  // namespace continuum::app
