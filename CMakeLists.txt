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
option(CONTINUUM_FUZZ "Build only core and the libFuzzer targets of tests/fuzz (clang; ASan + UBSan)" OFF)

if(CONTINUUM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined -fno-sanitize-recover=all)
endif()

if(CONTINUUM_FUZZ)
  # libFuzzer targets: everything is compiled with coverage for libFuzzer and both sanitizers, UBSan
  # aborting on the first finding, asserts kept on whatever the build type; tests/fuzz links
  # -fsanitize=fuzzer. Only core and tests/fuzz are built.
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "CONTINUUM_FUZZ needs clang (libFuzzer), e.g. CC=clang-14 CXX=clang++-14")
  endif()
  if(CONTINUUM_SANITIZE)
    message(FATAL_ERROR "CONTINUUM_FUZZ already builds with the sanitizers; leave CONTINUUM_SANITIZE off")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer
                      -g -UNDEBUG)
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
if(CONTINUUM_FUZZ)
  add_subdirectory(tests/fuzz)
  return()
endif()
add_subdirectory(app/cli)
if(CONTINUUM_BUILD_APP)
  add_subdirectory(render)
  add_subdirectory(app)
endif()

if(CONTINUUM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
