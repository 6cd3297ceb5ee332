// GlfwContext: a window with a GL 3.3 core context. GLFW must not include a GL header here.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <string>

#include "render/context.hpp"
#include "render/gl_loader.hpp"

namespace continuum::render {

namespace {

// GLFW reports errors through one process-wide callback; the latest message goes into the next Error.
std::string& lastGlfwError() {
  static std::string message;
  return message;
}

void onGlfwError(int code, const char* description) {
  lastGlfwError() = std::string(description != nullptr ? description : "unknown error") + " (GLFW error " +
                    std::to_string(code) + ")";
}

std::string takeGlfwError() {
  std::string message = lastGlfwError().empty() ? std::string("no details from GLFW") : lastGlfwError();
  lastGlfwError().clear();
  return message;
}

}  // namespace

core::Result<std::unique_ptr<GlfwContext>> GlfwContext::create(const WindowOptions& options) {
  if (options.size.width <= 0 || options.size.height <= 0) {
    return core::Error{"window size " + std::to_string(options.size.width) + "x" + std::to_string(options.size.height) +
                       " is not positive"};
  }
  glfwSetErrorCallback(onGlfwError);
  if (glfwInit() != GLFW_TRUE) return core::Error{"cannot initialize GLFW: " + takeGlfwError()};
  glfwDefaultWindowHints();
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  glfwWindowHint(GLFW_VISIBLE, options.visible ? GLFW_TRUE : GLFW_FALSE);
  glfwWindowHint(GLFW_SAMPLES, 0);
  GLFWwindow* window =
      glfwCreateWindow(options.size.width, options.size.height, options.title.c_str(), nullptr, nullptr);
  if (window == nullptr) {
    const std::string why = takeGlfwError();
    glfwTerminate();
    return core::Error{"cannot open a window with an OpenGL 3.3 core context: " + why};
  }
  std::unique_ptr<GlfwContext> result(new GlfwContext(window));
  if (auto current = result->makeCurrent(); !current) return current.error();
  glfwSwapInterval(options.vsync ? 1 : 0);
  return result;
}

GlfwContext::~GlfwContext() {
  if (window_ != nullptr) glfwDestroyWindow(window_);
  glfwTerminate();
}

core::Status GlfwContext::makeCurrent() {
  glfwMakeContextCurrent(window_);
  if (auto loaded = loadGl(glfwGetProcAddress); !loaded) return core::Error{"GLFW: " + loaded.error().message};
  return core::Ok{};
}

Size GlfwContext::framebufferSize() const {
  Size s;
  glfwGetFramebufferSize(window_, &s.width, &s.height);
  return s;
}

Size GlfwContext::windowSize() const {
  Size s;
  glfwGetWindowSize(window_, &s.width, &s.height);
  return s;
}

float GlfwContext::contentScale() const {
  float x = 1.0f;
  float y = 1.0f;
  glfwGetWindowContentScale(window_, &x, &y);
  return x > 0.0f ? x : 1.0f;
}

void GlfwContext::setTitle(const std::string& title) {
  glfwSetWindowTitle(window_, title.c_str());
}

GlProc GlfwContext::getProcAddress(const char* name) const {
  return glfwGetProcAddress(name);
}

void GlfwContext::present() {
  glfwSwapBuffers(window_);
}

}  // namespace continuum::render
