# Renderer tests (label render): the CPU geometry of render/flatten.hpp, PNG writing and the View as one ctest
# entry per test, and the pixel tests (suites named Gl*, label gl too) as one entry that renders offscreen (OSMesa). Without an
# offscreen context the pixel tests skip loudly (exit 77), or fail when CI=true. Rendered PNGs go to
# ${CMAKE_CURRENT_BINARY_DIR}/output. render_bench (not a test) times the renderer against ImGui's draw list.
set(CONTINUUM_RENDER_OUTPUT_DIR ${CMAKE_CURRENT_BINARY_DIR}/output)
file(MAKE_DIRECTORY ${CONTINUUM_RENDER_OUTPUT_DIR})

find_package(ZLIB REQUIRED)
add_executable(render_tests flatten_tests.cpp image_tests.cpp renderer_tests.cpp test_scenes.cpp view_tests.cpp)
target_link_libraries(render_tests PRIVATE continuum_render continuum_core continuum_test_support ZLIB::ZLIB
                                           continuum_warnings)
target_compile_definitions(render_tests PRIVATE CONTINUUM_RENDER_OUTPUT_DIR="${CONTINUUM_RENDER_OUTPUT_DIR}")
continuum_gtest(render_tests LABELS render DISCOVER_OPTIONS TEST_FILTER "-Gl*")
continuum_test(render_pixels LABELS render gl TIMEOUT 600 COMMAND render_tests --gtest_filter=Gl*)

# The ImGui side of the comparison uses the editor's ImGui with its glad-compiled OpenGL 3 backend.
if(CONTINUUM_BUILD_BENCHMARKS)
  add_executable(render_bench render_bench.cpp test_scenes.cpp)
  target_link_libraries(render_bench PRIVATE continuum_editor continuum_render continuum_core continuum_warnings)
  target_compile_definitions(render_bench PRIVATE CONTINUUM_RENDER_OUTPUT_DIR="${CONTINUUM_RENDER_OUTPUT_DIR}")
endif()
