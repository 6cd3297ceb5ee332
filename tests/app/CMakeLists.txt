# GL tests (label gl): the editor's pure pieces (View, command line, layout), the editor rendered offscreen
# (OSMesa) through the executable and in-process, and a window smoke test under Xvfb. Without a GL context
# or Xvfb the offscreen and window tests skip loudly (exit 77), or fail when CI=true. Rendered PNGs and the
# screenshot go to ${CMAKE_CURRENT_BINARY_DIR}/output.
set(CONTINUUM_GL_OUTPUT_DIR ${CMAKE_CURRENT_BINARY_DIR}/output)
file(MAKE_DIRECTORY ${CONTINUUM_GL_OUTPUT_DIR})
set(CONTINUUM_GL_TEST_DEFINITIONS
    CONTINUUM_EXE="$<TARGET_FILE:continuum>"
    CONTINUUM_GL_OUTPUT_DIR="${CONTINUUM_GL_OUTPUT_DIR}"
    CONTINUUM_GL_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data/gl"
    CONTINUUM_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/assets/examples")

add_executable(gl_unit_tests editor_unit_tests.cpp)
target_link_libraries(gl_unit_tests PRIVATE continuum_editor GTest::gtest_main continuum_warnings)
target_compile_definitions(gl_unit_tests PRIVATE ${CONTINUUM_GL_TEST_DEFINITIONS})
add_dependencies(gl_unit_tests continuum)
gtest_discover_tests(gl_unit_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS gl)

# One ctest entry: its main() probes for an offscreen context and exits 77 (skipped) without one.
add_executable(gl_offscreen_tests offscreen_tests.cpp)
target_link_libraries(gl_offscreen_tests PRIVATE continuum_editor GTest::gtest continuum_warnings)
target_compile_definitions(gl_offscreen_tests PRIVATE ${CONTINUUM_GL_TEST_DEFINITIONS})
add_dependencies(gl_offscreen_tests continuum)
add_test(NAME gl_offscreen COMMAND gl_offscreen_tests)
set_tests_properties(gl_offscreen PROPERTIES LABELS gl SKIP_RETURN_CODE 77 TIMEOUT 300)

add_test(NAME gl_window_smoke
         COMMAND bash ${PROJECT_SOURCE_DIR}/tests/scripts/window_smoke.sh $<TARGET_FILE:continuum>
                 ${PROJECT_SOURCE_DIR}/assets/examples/lecture-continuity.continuum.json ${CONTINUUM_GL_OUTPUT_DIR})
set_tests_properties(gl_window_smoke PROPERTIES LABELS gl SKIP_RETURN_CODE 77 TIMEOUT 120)
