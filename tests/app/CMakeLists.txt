# App tests (label app): the editor's pure pieces (command line, layout, palette, scene builder, also
# through a view, the scene cache, the file browser's listing, the recent files), the file browser's dialog in
# a headless ImGui context, the editor rendered offscreen (OSMesa) through the executable and in-process, a
# window smoke test under Xvfb (these two labelled gl too), and the frame-time benchmark's smoke run. Without a
# GL context or Xvfb the offscreen and window tests skip loudly (exit 77), or fail when CI=true. Rendered PNGs
# and the screenshot go to ${CMAKE_CURRENT_BINARY_DIR}/output.
set(CONTINUUM_APP_OUTPUT_DIR ${CMAKE_CURRENT_BINARY_DIR}/output)
file(MAKE_DIRECTORY ${CONTINUUM_APP_OUTPUT_DIR})
set(CONTINUUM_APP_TEST_DEFINITIONS
    CONTINUUM_EXE="$<TARGET_FILE:continuum>"
    CONTINUUM_APP_OUTPUT_DIR="${CONTINUUM_APP_OUTPUT_DIR}"
    CONTINUUM_APP_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data/app"
    CONTINUUM_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/assets/examples")

add_executable(app_unit_tests editor_unit_tests.cpp controller_tests.cpp curvature_plot_tests.cpp compared_curves_tests.cpp scene_builder_tests.cpp
                              scene_cache_tests.cpp file_browser_tests.cpp recent_files_tests.cpp
                              overlay_scene_tests.cpp parameterization_table_tests.cpp)
target_link_libraries(app_unit_tests PRIVATE continuum_editor GTest::gtest_main continuum_warnings)
target_include_directories(app_unit_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)  # temp_dir.hpp, scoped_env.hpp
target_compile_definitions(app_unit_tests PRIVATE CONTINUUM_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/assets/examples")
continuum_gtest(app_unit_tests LABELS app)

# plot_bench (not a test): what the curvature plot costs per frame on a 10^4-knot curve (docs/performance.md).
if(CONTINUUM_BUILD_BENCHMARKS)
  add_executable(plot_bench plot_bench.cpp)
  target_link_libraries(plot_bench PRIVATE continuum_editor continuum_core continuum_warnings)
endif()

# One ctest entry: its main() probes for an offscreen context and exits 77 (skipped) without one.
add_executable(app_offscreen_tests offscreen_tests.cpp overlay_panel_pass_tests.cpp editor_actions_tests.cpp)
target_link_libraries(app_offscreen_tests PRIVATE continuum_editor continuum_test_support continuum_warnings)
target_compile_definitions(app_offscreen_tests PRIVATE ${CONTINUUM_APP_TEST_DEFINITIONS})
add_dependencies(app_offscreen_tests continuum)
continuum_test(app_offscreen LABELS app gl TIMEOUT 300 COMMAND app_offscreen_tests)

continuum_test(app_window_smoke LABELS app gl
               COMMAND bash ${PROJECT_SOURCE_DIR}/tests/scripts/skip_or_fail.sh app_window_smoke
                       bash ${PROJECT_SOURCE_DIR}/tests/scripts/window_smoke.sh $<TARGET_FILE:continuum>
                       ${PROJECT_SOURCE_DIR}/assets/examples/lecture-continuity.continuum.json ${CONTINUUM_APP_OUTPUT_DIR})

# Editing in the real window under Xvfb: a mouse drag of a knot, Ctrl+Z, a mode key, checked on screenshots.
continuum_test(app_window_edit LABELS app gl
               COMMAND bash ${PROJECT_SOURCE_DIR}/tests/scripts/skip_or_fail.sh app_window_edit
                       bash ${PROJECT_SOURCE_DIR}/tests/scripts/window_edit.sh $<TARGET_FILE:continuum>
                       ${PROJECT_SOURCE_DIR}/tests/data/app/edit-drag.continuum.json ${CONTINUUM_APP_OUTPUT_DIR})

# The frame-time benchmark's smoke run (tests/scripts/bench_frames.sh --quick, docs/performance.md "Editor frame
# time"): a 200-knot scene dragged once with each canvas; both must log frames during the drag and show the same
# picture. No timing goal here (the benchmark itself is run by hand).
continuum_test(app_bench_frames_quick LABELS app gl TIMEOUT 180
               COMMAND bash ${PROJECT_SOURCE_DIR}/tests/scripts/skip_or_fail.sh app_bench_frames_quick
                       bash ${PROJECT_SOURCE_DIR}/tests/scripts/bench_frames.sh $<TARGET_FILE:continuum> --quick
                       --out ${CONTINUUM_APP_OUTPUT_DIR}/bench_frames)
