# Renderer tests (label render): the CPU geometry of render/flatten.hpp and PNG writing as one ctest entry per
# test, and the pixel tests (suites named Gl*, label gl too) as one entry that renders offscreen (OSMesa). Without an
# offscreen context the pixel tests skip loudly (exit 77), or fail when CI=true. Rendered PNGs go to
# ${CMAKE_CURRENT_BINARY_DIR}/output. render_bench (not a test) times the renderer against ImGui's draw list.
set(CONTINUUM_RENDER_OUTPUT_DIR ${CMAKE_CURRENT_BINARY_DIR}/output)
file(MAKE_DIRECTORY ${CONTINUUM_RENDER_OUTPUT_DIR})

find_package(ZLIB REQUIRED)
add_executable(render_tests flatten_tests.cpp image_tests.cpp renderer_tests.cpp test_scenes.cpp)
target_link_libraries(render_tests PRIVATE continuum_render continuum_core GTest::gtest ZLIB::ZLIB continuum_warnings)
target_compile_definitions(render_tests PRIVATE CONTINUUM_RENDER_OUTPUT_DIR="${CONTINUUM_RENDER_OUTPUT_DIR}")
gtest_discover_tests(render_tests TEST_FILTER "-Gl*" DISCOVERY_TIMEOUT 60 PROPERTIES LABELS render)
add_test(NAME render_pixels COMMAND render_tests --gtest_filter=Gl*)
set_tests_properties(render_pixels PROPERTIES LABELS "render;gl" SKIP_RETURN_CODE 77 TIMEOUT 600)

# The ImGui side of the comparison uses the editor's ImGui with its glad-compiled OpenGL 3 backend.
if(CONTINUUM_BUILD_BENCHMARKS)
  add_executable(render_bench render_bench.cpp test_scenes.cpp)
  target_link_libraries(render_bench PRIVATE continuum_editor continuum_render continuum_core continuum_warnings)
  target_compile_definitions(render_bench PRIVATE CONTINUUM_RENDER_OUTPUT_DIR="${CONTINUUM_RENDER_OUTPUT_DIR}")
endif()
