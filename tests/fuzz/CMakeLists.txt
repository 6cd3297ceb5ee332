# libFuzzer targets (CONTINUUM_FUZZ=ON, clang only): each links -fsanitize=fuzzer,address,undefined against
# continuum_core, which the top-level CMakeLists.txt compiles with -fsanitize=fuzzer-no-link,address,undefined.
# Run them with tests/fuzz/run.sh (README.md in this folder).
function(continuum_fuzz_target name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE continuum_core continuum_warnings)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endfunction()

continuum_fuzz_target(fuzz_document fuzz_document.cpp)
continuum_fuzz_target(fuzz_spline fuzz_spline.cpp)
continuum_fuzz_target(fuzz_fit fuzz_fit.cpp)
continuum_fuzz_target(fuzz_events fuzz_events.cpp)
continuum_fuzz_target(fuzz_edit fuzz_edit.cpp)
# The option readers without the rest of app/cli: args.cpp and options.cpp include only the standard
# library, core/ and render/context.hpp (a header without GL).
continuum_fuzz_target(fuzz_options fuzz_options.cpp ${PROJECT_SOURCE_DIR}/app/cli/args.cpp
                      ${PROJECT_SOURCE_DIR}/app/options.cpp)
