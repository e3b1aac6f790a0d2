# Benchmarks (not timed tests): print figures next to a named reference measured in the same
# run. Not part of `all`, so the README's test command does not compile them; build and run
# everything with scripts/bench.sh (target manimo_bench, plus the Python references).
find_package(benchmark QUIET)
if(NOT benchmark_FOUND)
  message(STATUS "Google Benchmark not found (Debian: libbenchmark-dev); bench/ is skipped")
  return()
endif()

file(GLOB BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(manimo_bench EXCLUDE_FROM_ALL ${BENCH_SOURCES})
target_link_libraries(manimo_bench PRIVATE manimo_core manimo_ui_actions benchmark::benchmark
                      benchmark::benchmark_main)  # ui: the editor's live re-embedding path
# Its sources include each other from the repo root ("bench/bench_support.h"), as app/ does.
set(bench_root ${CMAKE_BINARY_DIR}/include/manimo_bench)
file(MAKE_DIRECTORY ${bench_root})
file(CREATE_LINK ${CMAKE_SOURCE_DIR}/bench ${bench_root}/bench SYMBOLIC)
target_include_directories(manimo_bench PRIVATE ${bench_root})
target_compile_definitions(manimo_bench PRIVATE
  MANIMO_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  MANIMO_BANDAI_DIR="${CMAKE_SOURCE_DIR}/../shared/data/bandai")

# A light check that runs with the test suite without compiling the benchmarks: the scripts
# that drive them parse, and the table maker formats a recorded result.
find_program(BENCH_SYSTEM_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(BENCH_SYSTEM_PYTHON)
  add_test(NAME bench_scripts
           COMMAND bash -c "bash -n scripts/bench.sh && ${BENCH_SYSTEM_PYTHON} bench/bench_table.py --self-test"
           WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
endif()
