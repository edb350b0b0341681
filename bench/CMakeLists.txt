# Benchmarks (Google Benchmark); peers (Chipmunk2D, Box2D 2.4, Box2D v3) are optional.

# The suites behind `meko bench` are a library here (bench/suites), run by the meko-bench executable;
# `meko bench` finds meko-bench next to itself and hands it its arguments, so the shipped `meko`
# contains no benchmark and links no peer engine. The peers run in child executables (bench/peers).
if(TARGET meko_meshgen)
  find_package(CLI11 2.1 REQUIRED)
  find_package(nlohmann_json 3.10 REQUIRED)
  file(GLOB MEKO_BENCH_SUITE_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/suites/*.cpp")
  list(REMOVE_ITEM MEKO_BENCH_SUITE_SOURCES "${CMAKE_CURRENT_SOURCE_DIR}/suites/bench_main.cpp")
  add_library(meko_bench_suites STATIC ${MEKO_BENCH_SUITE_SOURCES})
  target_include_directories(meko_bench_suites PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/suites")
  target_link_libraries(meko_bench_suites PUBLIC meko::meshgen meko::runtime_internal nlohmann_json::nlohmann_json
                                          PRIVATE meko::warnings)
  # Build facts recorded in every result file (of this benchmark binary, not of the shipped meko).
  target_compile_definitions(meko_bench_suites PRIVATE
    MEKO_VERSION="${PROJECT_VERSION}"
    MEKO_BENCH_BUILD_TYPE="$<CONFIG>"
    MEKO_BENCH_COMPILER="${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}")
  add_executable(meko-bench suites/bench_main.cpp)
  target_link_libraries(meko-bench PRIVATE meko_bench_suites CLI11::CLI11 meko::warnings)
  target_compile_definitions(meko-bench PRIVATE MEKO_VERSION="${PROJECT_VERSION}")
  add_subdirectory(peers)
endif()

find_package(benchmark 1.7 QUIET)
if(benchmark_FOUND)
  add_executable(meko_bench_runtime ${CMAKE_CURRENT_SOURCE_DIR}/runtime_bench.cpp)
  target_link_libraries(meko_bench_runtime PRIVATE meko::runtime_internal meko::fixtures benchmark::benchmark meko::warnings)
else()
  message(STATUS "meko bench: Google Benchmark not found (libbenchmark-dev), meko_bench_runtime is skipped")
endif()

# A fixed number of steps of one world, for instruction counters (callgrind): what a change costs a
# scene that does not use it, measured exactly whatever the machine's load (docs/benchmarks.md).
add_executable(meko_step_cost ${CMAKE_CURRENT_SOURCE_DIR}/step_cost.cpp)
target_link_libraries(meko_step_cost PRIVATE meko::runtime meko::fixtures meko::warnings)

# Queries on the peers scene for instruction counters (bench/query_cost.py: bench/results/queries.json).
# It builds the scene from bench_drop_problem.cpp alone, so it needs neither meshgen nor the suites.
add_executable(meko_query_cost ${CMAKE_CURRENT_SOURCE_DIR}/query_cost.cpp
                               ${CMAKE_CURRENT_SOURCE_DIR}/suites/bench_drop_problem.cpp)
target_include_directories(meko_query_cost PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/suites)
target_compile_definitions(meko_query_cost PRIVATE MEKO_SAMPLES_DIR="${PROJECT_SOURCE_DIR}/samples")
target_link_libraries(meko_query_cost PRIVATE meko::runtime meko::warnings)

# --- meshgen: every mesh algorithm on hulls of 10 to 1,000 vertices (results: bench/results/meshgen.json) ---
find_package(benchmark QUIET)
if(TARGET meko_meshgen AND benchmark_FOUND)
  add_executable(meko_bench_meshgen meshgen_bench.cpp)
  target_link_libraries(meko_bench_meshgen PRIVATE meko::meshgen benchmark::benchmark meko::warnings)
endif()
