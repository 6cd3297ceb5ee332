find_package(GTest REQUIRED)
include(GoogleTest)

# Core unit and oracle tests: link nothing graphical.
file(GLOB CONTINUUM_CORE_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/core/*.cpp)
add_executable(core_tests ${CONTINUUM_CORE_TEST_SOURCES})
target_link_libraries(core_tests PRIVATE continuum_core nlohmann_json::nlohmann_json GTest::gtest_main continuum_warnings)
target_compile_definitions(core_tests PRIVATE CONTINUUM_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
                                              CONTINUUM_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/assets/examples")
gtest_discover_tests(core_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS core)

# core/ must never include GL, GLFW, glad or ImGui.
add_test(NAME core_includes_no_graphics
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts/check_core_includes.sh ${PROJECT_SOURCE_DIR}/core)
set_tests_properties(core_includes_no_graphics PROPERTIES LABELS core)

if(CONTINUUM_BUILD_APP)
  # CLI tests run the real executable as a subprocess.
  file(GLOB CONTINUUM_CLI_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
  add_executable(cli_tests ${CONTINUUM_CLI_TEST_SOURCES})
  target_link_libraries(cli_tests PRIVATE continuum_core nlohmann_json::nlohmann_json GTest::gtest_main continuum_warnings)
  target_compile_definitions(cli_tests PRIVATE CONTINUUM_EXE="$<TARGET_FILE:continuum>"
                                               CONTINUUM_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
                                               CONTINUUM_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/assets/examples")
  add_dependencies(cli_tests continuum)
  gtest_discover_tests(cli_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS cli)

  # fit against scipy's CubicSpline, an independent implementation (Debian's python3-scipy).
  add_test(NAME fit_matches_scipy COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/scripts/scipy_fit_check.py
                                          $<TARGET_FILE:continuum>)
  set_tests_properties(fit_matches_scipy PROPERTIES LABELS "cli;scipy" SKIP_RETURN_CODE 77)

  add_subdirectory(gl)
  add_subdirectory(image)
  add_subdirectory(render)
endif()

if(CONTINUUM_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
