# Benchmarks (Google Benchmark); peers (Chipmunk2D, Box2D 2.4, Box2D v3) are optional.

# --- bench engineer: `meko bench` peers, build facts and plot script; runtime micro-benchmarks ---
# The peers are optional: each is compiled into `meko bench` only when its Debian package is found.
if(TARGET meko)
  find_path(MEKO_CHIPMUNK_INCLUDE_DIR chipmunk/chipmunk.h)
  find_library(MEKO_CHIPMUNK_LIBRARY chipmunk)
  if(MEKO_CHIPMUNK_INCLUDE_DIR AND MEKO_CHIPMUNK_LIBRARY)
    target_include_directories(meko SYSTEM PRIVATE ${MEKO_CHIPMUNK_INCLUDE_DIR})
    target_link_libraries(meko PRIVATE ${MEKO_CHIPMUNK_LIBRARY})
    target_compile_definitions(meko PRIVATE MEKO_BENCH_HAVE_CHIPMUNK=1)
  else()
    message(STATUS "meko bench: Chipmunk2D not found (libchipmunk-dev), its peer benchmark is skipped")
  endif()
  add_subdirectory(peers/box2d) # Debian's Box2D 2.4; before peers/box2d_v3 (see there)
  target_compile_definitions(meko PRIVATE
    MEKO_BENCH_BUILD_TYPE="$<CONFIG>"
    MEKO_BENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    MEKO_BENCH_COMPILER="${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}")
endif()

# Box2D v3 is not packaged by Debian: given its source tree, the peer is built into its own
# executable, meko-bench-box2d-v3, which `meko bench` runs next to itself (see docs/benchmarks.md).
set(MEKO_BOX2D_V3_DIR "" CACHE PATH "Box2D v3.2 source tree for the box2d-v3 peer benchmark (empty: skipped)")
if(MEKO_BOX2D_V3_DIR AND TARGET meko)
  add_subdirectory(peers/box2d_v3)
  target_compile_definitions(meko PRIVATE MEKO_BENCH_HAVE_BOX2D_V3=1)
  add_dependencies(meko meko-bench-box2d-v3) # building meko builds the peer it runs
elseif(MEKO_BOX2D_V3_DIR)
  message(STATUS "meko bench: MEKO_BOX2D_V3_DIR is set but the meko CLI is not built, box2d-v3 is skipped")
endif()

find_package(benchmark 1.7 QUIET)
if(benchmark_FOUND)
  add_executable(meko_bench_runtime ${CMAKE_CURRENT_SOURCE_DIR}/runtime_bench.cpp)
  target_link_libraries(meko_bench_runtime PRIVATE meko::runtime benchmark::benchmark meko::warnings)
else()
  message(STATUS "meko bench: Google Benchmark not found (libbenchmark-dev), meko_bench_runtime is skipped")
endif()

# A fixed number of steps of one world, for instruction counters (callgrind): what a change costs a
# scene that does not use it, measured exactly whatever the machine's load (docs/benchmarks.md).
add_executable(meko_step_cost ${CMAKE_CURRENT_SOURCE_DIR}/step_cost.cpp)
target_link_libraries(meko_step_cost PRIVATE meko::runtime meko::warnings)

# --- meshgen: every mesh algorithm on hulls of 10 to 1,000 vertices (results: bench/results/meshgen.json) ---
find_package(benchmark QUIET)
if(TARGET meko_meshgen AND benchmark_FOUND)
  add_executable(meko_bench_meshgen meshgen_bench.cpp)
  target_link_libraries(meko_bench_meshgen PRIVATE meko::meshgen benchmark::benchmark meko::warnings)
endif()
