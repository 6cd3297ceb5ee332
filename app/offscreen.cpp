#include "app/offscreen.hpp"

#include <cassert>
#include <cmath>
#include <iostream>
#include <new>

#include <imgui.h>

#include "app/editor_frame.hpp"
#include "app/keys.hpp"

namespace continuum::app {

core::Result<std::unique_ptr<OffscreenEditor>> OffscreenEditor::create(render::Size size, double pixelRatio) {
  assert(pixelRatio > 0.0 && "OffscreenEditor::create: the pixel ratio must be positive");
  const render::Size framebuffer{static_cast<int>(std::lround(size.width * pixelRatio)),
                                 static_cast<int>(std::lround(size.height * pixelRatio))};
  auto context = render::createOffscreenContext(framebuffer);
  if (!context) return context.error();
  std::unique_ptr<OffscreenEditor> result(new OffscreenEditor(std::move(context).value(), size, pixelRatio));
  if (auto ready = result->session_->initRenderer(); !ready) return ready.error();
  auto renderer = render::Renderer::create();
  if (!renderer) return core::Error{"the scene renderer could not start: " + renderer.error().message};
  result->renderer_ = std::move(renderer).value();
  return result;
}

OffscreenEditor::OffscreenEditor(std::unique_ptr<render::GlContext> context, render::Size size, double pixelRatio)
    : context_(std::move(context)), size_(size), framebuffer_(context_->framebufferSize()), pixelRatio_(pixelRatio) {
  session_ = std::make_unique<ImGuiSession>(UiMetrics{1.0f}, static_cast<float>(pixelRatio));
  ImGuiIO& io = ImGui::GetIO();
  io.BackendPlatformName = "continuum_offscreen";
  setGlfwKeyMap(io);
  editor_ = std::make_unique<Editor>(session_->metrics(), glfwKeyCodes());
  if (session_->fontPath().empty()) editor_->post("No TTF font found: text uses ImGui's small font", Severity::Warning);
}

OffscreenEditor::~OffscreenEditor() {
  editor_.reset();
  if (context_) (void)context_->makeCurrent();
  renderer_.reset();
  session_.reset();
}

void OffscreenEditor::frame(const std::function<void(ImGuiIO&)>& input) {
  ImGuiIO& io = ImGui::GetIO();
  io.DisplaySize = ImVec2(static_cast<float>(size_.width), static_cast<float>(size_.height));
  io.DisplayFramebufferScale = ImVec2(static_cast<float>(pixelRatio_), static_cast<float>(pixelRatio_));
  io.DeltaTime = kFrameSeconds;
  io.MouseWheel = 0.0f;
  io.MouseWheelH = 0.0f;
  if (input) input(io);
  applyStyleRequest(*editor_, *session_);
  canvasStatus_ = runEditorFrame(*editor_, *renderer_, framebuffer_);
  context_->present();
}

void OffscreenEditor::applyStyle(const EditorOptions& options) {
  if (!options.uiScale && !options.theme) return;
  session_->setStyle(options.uiScale.value_or(session_->metrics().scale), options.theme.value_or(session_->theme()));
  editor_->setMetrics(session_->metrics(), session_->theme());
}

render::Image OffscreenEditor::read() const {
  return render::readFramebuffer(framebuffer_);
}

int runOffscreen(const EditorOptions& options, std::istream& in, std::ostream& err) {
  try {
    auto offscreen = OffscreenEditor::create(options.size);
    if (!offscreen) {
      err << "continuum: " << offscreen.error().message << "\n";
      return 1;
    }
    startEditor((*offscreen)->editor(), options, in, err);
    (*offscreen)->applyStyle(options);
    for (int i = 0; i < options.offscreenFrames; ++i) (*offscreen)->frame();
    if (const core::Status& canvas = (*offscreen)->canvasStatus(); !canvas) {
      err << "continuum: " << canvas.error().message << "\n";
      return 1;
    }
    const render::Image image = (*offscreen)->read();
    if (auto written = render::writePng(image, *options.offscreenPng); !written) {
      err << "continuum: " << written.error().message << "\n";
      return 1;
    }
    return 0;
  } catch (const std::bad_alloc&) {  // The document, its scene or the frame: a message, not an abort.
    err << "continuum: out of memory\n";
    return 1;
  }
}

}  // namespace continuum::app
