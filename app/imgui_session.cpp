#include "app/imgui_session.hpp"

#include <cstdlib>
#include <fstream>
#include <iostream>

#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

namespace continuum::app {

namespace {

// Latin-1 and Latin Extended-A and -B (file names and captions in most European languages), combining
// diacritics, Greek (kappa, Delta), Cyrillic, general punctuation (dashes), super/subscripts (C0 G1 C2),
// arrows, mathematical operators and geometric shapes. Static: ImGui keeps the pointer for font (re)builds.
const ImWchar kGlyphRanges[] = {0x0020, 0x024F, 0x0300, 0x036F, 0x0370, 0x03FF, 0x0400, 0x04FF, 0x2000, 0x206F,
                                0x2070, 0x209F, 0x2190, 0x21FF, 0x2200, 0x22FF, 0x25A0, 0x25FF, 0};

ImVec4 colour(render::Rgb c, float alpha = 1.0f) {
  return ImVec4(c[0] / 255.0f, c[1] / 255.0f, c[2] / 255.0f, alpha);
}

void applyTheme(Theme theme, float styleScale) {
  ImGuiStyle& style = ImGui::GetStyle();
  style = ImGuiStyle();
  ImGui::StyleColorsLight(&style);
  style.WindowRounding = 0.0f;
  style.ChildRounding = 0.0f;
  style.FrameRounding = 2.0f;
  style.ScrollbarRounding = 2.0f;
  style.WindowBorderSize = 1.0f;
  style.FrameBorderSize = 1.0f;
  style.WindowTitleAlign = ImVec2(0.0f, 0.5f);
  ImVec4* c = style.Colors;
  c[ImGuiCol_Text] = colour(colours::kText);
  c[ImGuiCol_TextDisabled] = ImVec4(0.30f, 0.32f, 0.35f, 1.0f);
  c[ImGuiCol_WindowBg] = colour(colours::kPanel);
  c[ImGuiCol_ChildBg] = ImVec4(0, 0, 0, 0);
  c[ImGuiCol_PopupBg] = ImVec4(0.97f, 0.97f, 0.98f, 1.0f);
  c[ImGuiCol_Border] = colour(colours::kPanelBorder);
  c[ImGuiCol_FrameBg] = ImVec4(1.0f, 1.0f, 1.0f, 1.0f);
  c[ImGuiCol_FrameBgHovered] = ImVec4(0.86f, 0.91f, 1.0f, 1.0f);
  c[ImGuiCol_FrameBgActive] = ImVec4(0.76f, 0.84f, 1.0f, 1.0f);
  c[ImGuiCol_TitleBg] = ImVec4(0.78f, 0.81f, 0.86f, 1.0f);
  c[ImGuiCol_TitleBgActive] = ImVec4(0.70f, 0.75f, 0.82f, 1.0f);
  c[ImGuiCol_Header] = ImVec4(0.78f, 0.84f, 0.94f, 1.0f);
  c[ImGuiCol_HeaderHovered] = ImVec4(0.70f, 0.79f, 0.94f, 1.0f);
  c[ImGuiCol_HeaderActive] = ImVec4(0.60f, 0.72f, 0.92f, 1.0f);
  c[ImGuiCol_Separator] = colour(colours::kPanelBorder, 0.6f);
  c[ImGuiCol_TableHeaderBg] = ImVec4(0.80f, 0.83f, 0.88f, 1.0f);
  c[ImGuiCol_TableRowBgAlt] = ImVec4(0.0f, 0.0f, 0.0f, 0.04f);
  if (theme == Theme::HighContrast) {
    // White panels, black text and borders, saturated highlights; thicker frames.
    style.WindowBorderSize = 2.0f;
    style.FrameBorderSize = 1.5f;
    const ImVec4 black(0.0f, 0.0f, 0.0f, 1.0f), white(1.0f, 1.0f, 1.0f, 1.0f);
    c[ImGuiCol_TextDisabled] = ImVec4(0.15f, 0.15f, 0.15f, 1.0f);
    c[ImGuiCol_WindowBg] = white;
    c[ImGuiCol_PopupBg] = white;
    c[ImGuiCol_MenuBarBg] = ImVec4(0.92f, 0.92f, 0.92f, 1.0f);
    c[ImGuiCol_Border] = black;
    c[ImGuiCol_Separator] = black;
    c[ImGuiCol_Button] = ImVec4(0.90f, 0.90f, 0.90f, 1.0f);
    c[ImGuiCol_ButtonHovered] = ImVec4(1.0f, 0.85f, 0.2f, 1.0f);
    c[ImGuiCol_ButtonActive] = ImVec4(1.0f, 0.75f, 0.0f, 1.0f);
    c[ImGuiCol_FrameBgHovered] = ImVec4(1.0f, 0.93f, 0.6f, 1.0f);
    c[ImGuiCol_FrameBgActive] = ImVec4(1.0f, 0.85f, 0.2f, 1.0f);
    c[ImGuiCol_Header] = ImVec4(1.0f, 0.85f, 0.2f, 1.0f);
    c[ImGuiCol_HeaderHovered] = ImVec4(1.0f, 0.78f, 0.1f, 1.0f);
    c[ImGuiCol_HeaderActive] = ImVec4(1.0f, 0.70f, 0.0f, 1.0f);
    c[ImGuiCol_CheckMark] = black;
    c[ImGuiCol_TitleBg] = ImVec4(0.85f, 0.85f, 0.85f, 1.0f);
    c[ImGuiCol_TitleBgActive] = ImVec4(0.75f, 0.75f, 0.75f, 1.0f);
    c[ImGuiCol_TableHeaderBg] = ImVec4(0.85f, 0.85f, 0.85f, 1.0f);
    c[ImGuiCol_TableRowBgAlt] = ImVec4(0.0f, 0.0f, 0.0f, 0.07f);
    c[ImGuiCol_Tab] = ImVec4(0.85f, 0.85f, 0.85f, 1.0f);
    c[ImGuiCol_TabActive] = ImVec4(1.0f, 0.85f, 0.2f, 1.0f);
    c[ImGuiCol_TabHovered] = ImVec4(1.0f, 0.78f, 0.1f, 1.0f);
  }
  style.ScaleAllSizes(styleScale);
}

bool readable(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  return f.good();
}

}  // namespace

std::string findUiFont() {
  if (const char* custom = std::getenv("CONTINUUM_FONT"); custom != nullptr && *custom != '\0') {
    if (readable(custom)) return custom;
    std::cerr << "continuum: CONTINUUM_FONT=" << custom << " cannot be read; looking in the usual places\n";
  }
  static const char* const kCandidates[] = {
      "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf",      // Debian, Ubuntu (fonts-dejavu-core)
      "/usr/share/fonts/TTF/DejaVuSans.ttf",                  // Arch
      "/usr/share/fonts/dejavu/DejaVuSans.ttf",               // Fedora
      "/usr/share/fonts/dejavu-sans-fonts/DejaVuSans.ttf",    // Fedora (newer)
      "/usr/local/share/fonts/DejaVuSans.ttf",                //
      "/usr/share/fonts/truetype/noto/NotoSans-Regular.ttf",  // Debian (fonts-noto-core)
      "/usr/share/fonts/noto/NotoSans-Regular.ttf",           // Arch
  };
  for (const char* candidate : kCandidates) {
    if (readable(candidate)) return candidate;
  }
  return {};
}

ImGuiSession::ImGuiSession(UiMetrics metrics, float framebufferScale) : metrics_(metrics) {
  IMGUI_CHECKVERSION();
  context_ = ImGui::CreateContext();
  ImGui::SetCurrentContext(context_);
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;  // Runs and screenshots must not depend on the previous run.
  io.LogFilename = nullptr;
  raster_ = framebufferScale > 0.0f ? framebufferScale : 1.0f;
  loadFont();
  applyTheme(theme_, kBaseStyleScale * metrics_.scale);
}

void ImGuiSession::loadFont() {
  ImGuiIO& io = ImGui::GetIO();
  io.Fonts->Clear();
  fontPath_ = findUiFont();
  ImFont* font = nullptr;
  if (!fontPath_.empty()) {
    ImFontConfig config;
    config.OversampleH = 2;
    config.OversampleV = 2;
    font = io.Fonts->AddFontFromFileTTF(fontPath_.c_str(), metrics_.fontPx() * raster_, &config, kGlyphRanges);
  }
  if (font == nullptr) {
    std::cerr << "continuum: warning: no usable TTF font found (set CONTINUUM_FONT, or install fonts-dejavu-core);"
                 " using ImGui's small built-in font\n";
    fontPath_.clear();
    ImFontConfig config;
    config.SizePixels = 13.0f * raster_ * metrics_.scale;
    io.Fonts->AddFontDefault(&config);
  }
  io.FontGlobalScale = 1.0f / raster_;
}

void ImGuiSession::setStyle(float scale, Theme theme) {
  ImGui::SetCurrentContext(context_);
  const bool rescale = scale != metrics_.scale;
  metrics_.scale = scale;
  theme_ = theme;
  if (rescale) {
    loadFont();
    if (rendererReady_) {
      ImGui_ImplOpenGL3_DestroyFontsTexture();
      ImGui_ImplOpenGL3_CreateFontsTexture();
    }
  }
  applyTheme(theme_, kBaseStyleScale * metrics_.scale);
}

ImGuiSession::~ImGuiSession() {
  ImGui::SetCurrentContext(context_);
  shutdownRenderer();
  ImGui::DestroyContext(context_);
}

core::Status ImGuiSession::initRenderer() {
  ImGui::SetCurrentContext(context_);
  if (!ImGui_ImplOpenGL3_Init("#version 330 core")) {
    return core::Error{"ImGui's OpenGL 3 renderer could not start on this context"};
  }
  rendererReady_ = true;
  return core::Ok{};
}

void ImGuiSession::shutdownRenderer() {
  if (!rendererReady_) return;
  ImGui_ImplOpenGL3_Shutdown();
  rendererReady_ = false;
}

}  // namespace continuum::app
