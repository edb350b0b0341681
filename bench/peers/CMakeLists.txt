# The peer engines, each in a child executable that meko-bench runs (bench_peers_child.hpp), so that
# neither `meko` nor `meko-bench` links a peer library:
# - meko-bench-peers: Chipmunk2D 7 and Box2D 2.4 from Debian's packages, built when either is found;
# - meko-bench-box2d-v3: Box2D v3 from the source tree MEKO_BOX2D_V3_DIR names (box2d_v3/).
set(MEKO_BENCH_SUITES_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../suites")
set(MEKO_BENCH_CHILD_SOURCES "${MEKO_BENCH_SUITES_DIR}/bench_drop_problem.cpp"
                             "${MEKO_BENCH_SUITES_DIR}/bench_peers_child.cpp")

find_path(MEKO_CHIPMUNK_INCLUDE_DIR chipmunk/chipmunk.h)
find_library(MEKO_CHIPMUNK_LIBRARY chipmunk)
add_subdirectory(box2d) # Debian's Box2D 2.4; before box2d_v3 (see there)

if((MEKO_CHIPMUNK_INCLUDE_DIR AND MEKO_CHIPMUNK_LIBRARY) OR TARGET meko_bench_box2d)
  add_executable(meko-bench-peers main.cpp chipmunk_engine.cpp box2d_engine.cpp ${MEKO_BENCH_CHILD_SOURCES})
  target_include_directories(meko-bench-peers PRIVATE "${MEKO_BENCH_SUITES_DIR}")
  target_link_libraries(meko-bench-peers PRIVATE meko::runtime_internal meko::warnings)
  if(MEKO_CHIPMUNK_INCLUDE_DIR AND MEKO_CHIPMUNK_LIBRARY)
    target_include_directories(meko-bench-peers SYSTEM PRIVATE ${MEKO_CHIPMUNK_INCLUDE_DIR})
    target_link_libraries(meko-bench-peers PRIVATE ${MEKO_CHIPMUNK_LIBRARY})
    target_compile_definitions(meko-bench-peers PRIVATE MEKO_BENCH_HAVE_CHIPMUNK=1)
  else()
    message(STATUS "meko bench: Chipmunk2D not found (libchipmunk-dev), its peer benchmark is skipped")
  endif()
  if(TARGET meko_bench_box2d)
    target_link_libraries(meko-bench-peers PRIVATE meko_bench_box2d)
  endif()
  target_compile_definitions(meko_bench_suites PRIVATE MEKO_BENCH_HAVE_PEERS=1)
  add_dependencies(meko-bench meko-bench-peers) # building meko-bench builds the peers it runs
else()
  message(STATUS "meko bench: neither Chipmunk2D nor Box2D 2.4 found, meko-bench-peers is not built")
endif()

# Box2D v3 is not packaged by Debian: given its source tree, the peer is built into its own
# executable, meko-bench-box2d-v3 (see docs/benchmarks.md).
set(MEKO_BOX2D_V3_DIR "" CACHE PATH "Box2D v3.2 source tree for the box2d-v3 peer benchmark (empty: skipped)")
if(MEKO_BOX2D_V3_DIR)
  add_subdirectory(box2d_v3)
  target_compile_definitions(meko_bench_suites PRIVATE MEKO_BENCH_HAVE_BOX2D_V3=1)
  add_dependencies(meko-bench meko-bench-box2d-v3)
endif()
