cmake_minimum_required(VERSION 3.25)
project(continuum VERSION 0.1 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# Every executable lands at the top of the build tree: build/continuum, build/core_tests, ...
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(CONTINUUM_BUILD_APP "Build the renderer, the editor and the GL tests (needs GL, GLFW, ImGui)" ON)
option(CONTINUUM_BUILD_TESTS "Build the tests" ON)
option(CONTINUUM_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(CONTINUUM_SANITIZE "Build with -fsanitize=address,undefined -fno-sanitize-recover=all" OFF)
option(CONTINUUM_WERROR "Treat warnings as errors on Continuum's own targets" ON)

if(CONTINUUM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined -fno-sanitize-recover=all)
endif()

# Warnings for our targets only (never for Debian's headers, which come in as system includes).
add_library(continuum_warnings INTERFACE)
target_compile_options(continuum_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wno-missing-field-initializers)
if(CONTINUUM_WERROR)
  target_compile_options(continuum_warnings INTERFACE -Werror)
endif()

find_package(glm REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

add_subdirectory(core)
add_subdirectory(app/cli)
if(CONTINUUM_BUILD_APP)
  add_subdirectory(render)
  add_subdirectory(app)
endif()

if(CONTINUUM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
