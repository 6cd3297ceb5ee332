# Google Benchmark programs (Debian's libbenchmark-dev). Not registered with ctest: they would only slow the
# suite down and their numbers mean nothing on a loaded machine. Run them by hand from a Release build:
#   build/core_bench                       # every case, about 20 s
#   build/core_bench --benchmark_filter='BM_Fit/2D/natural'
# tests/scripts/bench_vs_scipy.py compares `continuum bench` with scipy in one run (the README's table).
find_package(benchmark REQUIRED)

file(GLOB CONTINUUM_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(core_bench ${CONTINUUM_BENCH_SOURCES})
target_link_libraries(core_bench PRIVATE continuum_core benchmark::benchmark continuum_warnings)
