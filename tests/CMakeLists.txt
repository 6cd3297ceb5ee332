# The tests, by layer (one folder each, label in brackets):
#   core/   [core]    core unit and oracle tests; link nothing graphical (built with CONTINUUM_BUILD_APP=OFF too)
#   render/ [render]  the renderer's CPU geometry, PNG writing and the View; its pixel tests [render;gl]
#   app/    [app]     the editor's options, layout and scene builder; the editor offscreen and in a window [app;gl]
#   cli/    [cli]     every verb through the real executable, as a subprocess
#   image/  [render;gl] `continuum render`'s pictures: analytic checks and goldens (tests/data/golden)
#   support/          shared by the above: running a subprocess, "skip loudly, fail under CI=true"
# A test that cannot run here (no GL context, Xvfb or scipy) exits 77, which ctest reports as skipped; under
# CI=true it fails instead (tests/support/skip_or_fail.hpp, tests/scripts/skip_or_fail.sh).
find_package(GTest REQUIRED)
include(GoogleTest)

# Every test runs with HOME and XDG_CACHE_HOME inside the build tree, so that nothing it starts (Mesa's shader
# cache, the editor) writes to the user's home.
set(CONTINUUM_TEST_HOME ${CMAKE_CURRENT_BINARY_DIR}/home)
file(MAKE_DIRECTORY ${CONTINUUM_TEST_HOME}/.cache)
set(CONTINUUM_TEST_ENVIRONMENT "HOME=${CONTINUUM_TEST_HOME}" "XDG_CACHE_HOME=${CONTINUUM_TEST_HOME}/.cache")

# continuum_gtest(TARGET LABELS l... [DISCOVER_OPTIONS o...]): one ctest entry per GoogleTest test of TARGET,
# discovered when ctest runs. gtest_discover_tests would split list-valued PROPERTIES, so the labels and the
# environment are set by a ctest include file of our own, run after the discovery's, on the list of the
# discovered tests (TEST_LIST).
function(continuum_gtest target)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "LABELS;DISCOVER_OPTIONS")
  gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60 TEST_LIST ${target}_TESTS ${arg_DISCOVER_OPTIONS})
  set(properties ${CMAKE_CURRENT_BINARY_DIR}/${target}_properties.cmake)
  file(WRITE ${properties}
       "if(${target}_TESTS)\n"
       "  set_tests_properties(\${${target}_TESTS} PROPERTIES LABELS \"${arg_LABELS}\"\n"
       "                       ENVIRONMENT \"${CONTINUUM_TEST_ENVIRONMENT}\")\n"
       "endif()\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${properties})
endfunction()

# continuum_test(NAME LABELS l... [TIMEOUT s] COMMAND c...): one ctest entry; exit 77 counts as skipped.
function(continuum_test name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "TIMEOUT" "LABELS;COMMAND")
  if(NOT arg_TIMEOUT)
    set(arg_TIMEOUT 120)
  endif()
  add_test(NAME ${name} COMMAND ${arg_COMMAND})
  set_tests_properties(${name} PROPERTIES LABELS "${arg_LABELS}" ENVIRONMENT "${CONTINUUM_TEST_ENVIRONMENT}"
                                          SKIP_RETURN_CODE 77 TIMEOUT ${arg_TIMEOUT})
endfunction()

# Shared support: a subprocess runner and the skip rule. Needs nothing graphical.
add_library(continuum_test_support STATIC support/run_process.cpp support/skip_or_fail.cpp)
target_include_directories(continuum_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(continuum_test_support PUBLIC GTest::gtest PRIVATE continuum_warnings)

# Core unit and oracle tests: link nothing graphical.
file(GLOB CONTINUUM_CORE_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/core/*.cpp)
add_executable(core_tests ${CONTINUUM_CORE_TEST_SOURCES})
target_link_libraries(core_tests PRIVATE continuum_core nlohmann_json::nlohmann_json GTest::gtest_main continuum_warnings)
target_include_directories(core_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)  # temp_dir.hpp
target_compile_definitions(core_tests PRIVATE CONTINUUM_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
                                              CONTINUUM_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/assets/examples")
continuum_gtest(core_tests LABELS core)

# core/ must never include GL, GLFW, glad or ImGui.
continuum_test(core_includes_no_graphics LABELS core
               COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts/check_core_includes.sh ${PROJECT_SOURCE_DIR}/core)

if(CONTINUUM_BUILD_APP)
  # CLI tests run the real executable as a subprocess: every tests/cli/*.cpp.
  file(GLOB CONTINUUM_CLI_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
  add_executable(cli_tests ${CONTINUUM_CLI_TEST_SOURCES})
  target_link_libraries(cli_tests PRIVATE continuum_test_support continuum_render continuum_core nlohmann_json::nlohmann_json
                                          GTest::gtest_main continuum_warnings)
  target_compile_definitions(cli_tests PRIVATE CONTINUUM_EXE="$<TARGET_FILE:continuum>"
                                               CONTINUUM_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
                                               CONTINUUM_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/assets/examples")
  add_dependencies(cli_tests continuum)
  continuum_gtest(cli_tests LABELS cli)

  # fit against scipy's CubicSpline, an independent implementation (Debian's python3-scipy).
  continuum_test(fit_matches_scipy LABELS cli scipy
                 COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts/skip_or_fail.sh fit_matches_scipy /usr/bin/python3
                         ${CMAKE_CURRENT_SOURCE_DIR}/scripts/scipy_fit_check.py $<TARGET_FILE:continuum>)

  add_subdirectory(render)
  add_subdirectory(app)
  add_subdirectory(image)
endif()

if(CONTINUUM_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
