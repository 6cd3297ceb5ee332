# continuum_render: OpenGL 3.3 core through a glad2 loader generated at build time, the context interface
# (window through GLFW, offscreen through OSMesa), reading pixels back and writing PNG, and the View type.
# Never includes ImGui; the only library here that issues GL calls.
find_package(PkgConfig REQUIRED)
find_package(glfw3 3.3 REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
find_program(CONTINUUM_GLAD_EXECUTABLE glad REQUIRED DOC "glad2 generator (Debian: python3-glad)")

# glad2 loader for GL 3.3 core without extensions. --reproducible uses the specification bundled with glad
# (it never goes online); an empty --extensions keeps the header small.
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

add_library(continuum_render STATIC
  context.cpp
  glfw_context.cpp
  osmesa_context.cpp
  gl_loader.cpp
  frame.cpp
  image.cpp
  view.cpp)
target_link_libraries(continuum_render
  PUBLIC continuum_core continuum_glad
  PRIVATE glfw PkgConfig::OSMESA PkgConfig::STB ${CMAKE_DL_LIBS} continuum_warnings)
