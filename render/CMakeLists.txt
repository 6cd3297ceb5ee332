# continuum_render: OpenGL 3.3 core through a glad2 loader generated at build time, the context interface
# (window through GLFW, offscreen through OSMesa), reading pixels back and writing PNG, and the View type.
# The Renderer draws a plain Scene (render/scene.hpp) with shaders from assets/shaders/, embedded at build time.
# Never includes ImGui; the only library here that issues GL calls.
find_package(PkgConfig REQUIRED)
find_package(glfw3 3.3 REQUIRED)
find_package(ZLIB REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
find_program(CONTINUUM_GLAD_EXECUTABLE glad REQUIRED DOC "glad2 generator (Debian: python3-glad)")

# glad2 loader for GL 3.3 core and no extension (an empty --extensions; without it glad adds them all).
# --reproducible uses the specification bundled with glad (it never goes online).
set(CONTINUUM_GLAD_DIR ${CMAKE_CURRENT_BINARY_DIR}/glad)
add_custom_command(
  OUTPUT ${CONTINUUM_GLAD_DIR}/include/glad/gl.h ${CONTINUUM_GLAD_DIR}/src/gl.c
  COMMAND ${CONTINUUM_GLAD_EXECUTABLE} --quiet --api gl:core=3.3 --extensions= --reproducible
          --out-path ${CONTINUUM_GLAD_DIR} c
  COMMENT "Generating the glad GL 3.3 core loader"
  VERBATIM)
# Third-party generated source: compiled without Continuum's warning flags.
add_library(continuum_glad OBJECT ${CONTINUUM_GLAD_DIR}/src/gl.c ${CONTINUUM_GLAD_DIR}/include/glad/gl.h)
target_include_directories(continuum_glad SYSTEM PUBLIC ${CONTINUUM_GLAD_DIR}/include)
set_target_properties(continuum_glad PROPERTIES POSITION_INDEPENDENT_CODE ON)

# Shaders as a generated header (${CONTINUUM_SHADER_HEADER}), regenerated when a .glsl file changes.
set(CONTINUUM_SHADER_SOURCES
    ${PROJECT_SOURCE_DIR}/assets/shaders/stroke.vert.glsl
    ${PROJECT_SOURCE_DIR}/assets/shaders/stroke.frag.glsl
    ${PROJECT_SOURCE_DIR}/assets/shaders/glyph.vert.glsl
    ${PROJECT_SOURCE_DIR}/assets/shaders/glyph.frag.glsl)
set(CONTINUUM_SHADER_HEADER ${CMAKE_CURRENT_BINARY_DIR}/generated/shaders.hpp)
add_custom_command(
  OUTPUT ${CONTINUUM_SHADER_HEADER}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${CONTINUUM_SHADER_HEADER} "-DINPUTS=${CONTINUUM_SHADER_SOURCES}"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_shaders.cmake
  DEPENDS ${CONTINUUM_SHADER_SOURCES} ${CMAKE_CURRENT_SOURCE_DIR}/embed_shaders.cmake
  COMMENT "Embedding the GLSL shaders"
  VERBATIM)

add_library(continuum_render STATIC
  context.cpp
  glfw_context.cpp
  osmesa_context.cpp
  gl_loader.cpp
  frame.cpp
  image.cpp
  memory.cpp
  view.cpp
  scene.cpp
  flatten.cpp
  program.cpp
  renderer.cpp
  ${CONTINUUM_SHADER_HEADER})
target_include_directories(continuum_render PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(continuum_render
  PUBLIC continuum_core continuum_glad
  PRIVATE glfw PkgConfig::STB ZLIB::ZLIB ${CMAKE_DL_LIBS} continuum_warnings)
# OSMesa's header only: the library is opened with dlopen (osmesa_context.cpp), so that process start-up does
# not load LLVM for the verbs that never render.
target_include_directories(continuum_render SYSTEM PRIVATE ${OSMESA_INCLUDE_DIRS})
