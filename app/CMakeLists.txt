# The editor: continuum_editor (the UI, the command line, the offscreen and window loops; tests link it)
# and the `continuum` executable, which also runs the headless verbs of continuum_cli.
find_package(PkgConfig REQUIRED)
find_package(glfw3 3.3 REQUIRED)
find_package(Threads REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)

# Debian's libimgui.a ships an OpenGL 3 backend whose built-in loader fails under OSMesa; this one is
# compiled against glad instead (IMGUI_IMPL_OPENGL_LOADER_CUSTOM with glad's header forced in).
set(CONTINUUM_IMGUI_BACKENDS_DIR "/usr/share/doc/libimgui-dev/examples/backends"
    CACHE PATH "Folder holding ImGui's backend sources (imgui_impl_opengl3.cpp) of the installed ImGui")
if(NOT EXISTS "${CONTINUUM_IMGUI_BACKENDS_DIR}/imgui_impl_opengl3.cpp")
  message(FATAL_ERROR "imgui_impl_opengl3.cpp not found in CONTINUUM_IMGUI_BACKENDS_DIR="
                      "${CONTINUUM_IMGUI_BACKENDS_DIR} (Debian: libimgui-dev)")
endif()
# Third-party source: compiled without Continuum's warning flags.
add_library(continuum_imgui_opengl3 OBJECT "${CONTINUUM_IMGUI_BACKENDS_DIR}/imgui_impl_opengl3.cpp")
target_compile_definitions(continuum_imgui_opengl3 PRIVATE IMGUI_IMPL_OPENGL_LOADER_CUSTOM)
target_compile_options(continuum_imgui_opengl3 PRIVATE -include glad/gl.h)
target_include_directories(continuum_imgui_opengl3 PRIVATE "${IMGUI_INCLUDEDIR}/backends")
target_link_libraries(continuum_imgui_opengl3 PRIVATE PkgConfig::IMGUI continuum_glad)

add_library(continuum_editor STATIC
  cli/bench_edit.cpp
  cli/render.cpp
  cli/replay.cpp
  controller.cpp
  compared_curves.cpp
  curvature_plot.cpp
  editor.cpp
  editor_files.cpp
  editor_frame.cpp
  editor_menus.cpp
  editor_overlays.cpp
  editor_panels.cpp
  editor_plot.cpp
  editor_widgets.cpp
  export_png.cpp
  file_browser.cpp
  file_listing.cpp
  imgui_session.cpp
  keys.cpp
  naive_canvas.cpp
  offscreen.cpp
  options.cpp
  overlay_panels.cpp
  overlay_scene.cpp
  recent_files.cpp
  scene_builder.cpp
  scene_cache.cpp
  ui_style.cpp
  window.cpp)
# File > Open example looks beside the executable first (../assets/examples from a build tree), then here.
target_compile_definitions(continuum_editor PRIVATE CONTINUUM_SOURCE_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/assets/examples")
target_link_libraries(continuum_editor
  PUBLIC continuum_render continuum_cli continuum_core continuum_imgui_opengl3 PkgConfig::IMGUI glfw
  PRIVATE Threads::Threads continuum_warnings)

add_executable(continuum main.cpp)
target_link_libraries(continuum PRIVATE continuum_editor continuum_cli continuum_render continuum_core PkgConfig::IMGUI
                                        glfw continuum_warnings)
