# meko-bench-box2d-v3: the peers drop problem on Box2D v3, built from the source tree named by
# MEKO_BOX2D_V3_DIR (Box2D v3.2, https://github.com/erincatto/box2d, tag v3.2.0). Its own executable:
# v3's headers (box2d/box2d.h) and target (box2d::box2d) clash with Debian's Box2D 2.4 in meko.
# `meko bench --only peers` runs it next to meko-bench; see docs/benchmarks.md.
if(NOT EXISTS "${MEKO_BOX2D_V3_DIR}/CMakeLists.txt" OR NOT EXISTS "${MEKO_BOX2D_V3_DIR}/include/box2d/box2d.h")
  message(FATAL_ERROR "MEKO_BOX2D_V3_DIR=${MEKO_BOX2D_V3_DIR}: not a Box2D v3 source tree "
                      "(no CMakeLists.txt and include/box2d/box2d.h there)")
endif()

# The library only (they are ignored when Box2D is not the top-level project, but say so anyway).
set(BOX2D_SAMPLES OFF)
set(BOX2D_UNIT_TESTS OFF)
set(BOX2D_BENCHMARKS OFF)
set(BOX2D_VALIDATE OFF)
# SYSTEM: its headers raise no warnings in meko's flags; EXCLUDE_FROM_ALL: built only for the
# executable below, and not installed.
add_subdirectory("${MEKO_BOX2D_V3_DIR}" "${CMAKE_CURRENT_BINARY_DIR}/box2d-v3" EXCLUDE_FROM_ALL SYSTEM)

add_executable(meko-bench-box2d-v3 main.cpp ${MEKO_BENCH_CHILD_SOURCES})
target_include_directories(meko-bench-box2d-v3 PRIVATE "${MEKO_BENCH_SUITES_DIR}")
target_link_libraries(meko-bench-box2d-v3 PRIVATE box2d::box2d meko::runtime_internal meko::warnings)
