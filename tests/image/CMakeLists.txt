# Image tests (labels render, gl): `continuum render` run as a subprocess and its PNGs checked two ways.
#  - Analytic (analytic_tests.cpp): strokes of lines, a fitted circle and a parabola against their closed
#    forms through FORMAT.md's pixel mapping, view edges and aspect handling, comb teeth from MATH.md §7,
#    the defaults, and the usage/input/environment errors.
#  - Golden (golden_tests.cpp): typical scenes against tests/data/golden/*.png with (max, mean) thresholds;
#    CONTINUUM_UPDATE_GOLDENS=1 rewrites them (tests/data/golden/README.md).
#  - Overlay panels (overlay_panel_tests.cpp): the numbers box and the hodograph inset drawn over the picture,
#    at rectangles worked out by hand, in one or many pictures per process, and the editor's export against its
#    canvas with both on.
# One ctest entry: main() probes for an offscreen GL context and exits 77 (skipped, loudly) without one, or
# fails when CI=true. Rendered, actual and diff PNGs go to ${CMAKE_CURRENT_BINARY_DIR}/output.
find_package(PkgConfig REQUIRED)
pkg_check_modules(CONTINUUM_IMAGE_STB REQUIRED IMPORTED_TARGET stb)

set(CONTINUUM_IMAGE_OUTPUT_DIR ${CMAKE_CURRENT_BINARY_DIR}/output)
file(MAKE_DIRECTORY ${CONTINUUM_IMAGE_OUTPUT_DIR})

add_executable(image_tests
  image_tests_main.cpp
  image_support.cpp
  analytic_tests.cpp
  golden_tests.cpp
  overlay_tests.cpp
  overlay_panel_tests.cpp)
target_link_libraries(image_tests PRIVATE continuum_render continuum_test_support nlohmann_json::nlohmann_json
                                          PkgConfig::CONTINUUM_IMAGE_STB continuum_warnings)
target_compile_definitions(image_tests PRIVATE
  CONTINUUM_EXE="$<TARGET_FILE:continuum>"
  CONTINUUM_IMAGE_OUTPUT_DIR="${CONTINUUM_IMAGE_OUTPUT_DIR}"
  CONTINUUM_GOLDEN_DIR="${PROJECT_SOURCE_DIR}/tests/data/golden"
  CONTINUUM_IMAGE_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data/image"
  CONTINUUM_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/assets/examples")
add_dependencies(image_tests continuum)

continuum_test(image LABELS render gl COMMAND image_tests)
