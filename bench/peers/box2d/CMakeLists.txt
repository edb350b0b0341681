# Debian's Box2D 2.4 (libbox2d-dev) for meko-bench-peers' "box2d" engine, found in this folder of its
# own: the imported target box2d::box2d it creates is then visible here only, so Box2D v3's own
# box2d::box2d (bench/peers/box2d_v3, a sibling folder) cannot clash with it. meko-bench-peers links it
# through the wrapper meko_bench_box2d, whose link items resolve in this folder (to the imported 2.4
# library, not to v3). This folder must be added before bench/peers/box2d_v3: once v3's box2d::box2d
# exists, Box2D 2.4's package file would take it for its own target and create none.
find_package(box2d 2.4 CONFIG QUIET)
if(box2d_FOUND)
  get_target_property(MEKO_BOX2D_IMPORTED box2d::box2d IMPORTED)
  if(NOT MEKO_BOX2D_IMPORTED)
    message(FATAL_ERROR "meko bench: box2d::box2d is not Debian's Box2D 2.4 (add bench/peers/box2d before box2d_v3)")
  endif()
  add_library(meko_bench_box2d INTERFACE)
  target_link_libraries(meko_bench_box2d INTERFACE box2d::box2d)
  target_compile_definitions(meko_bench_box2d INTERFACE MEKO_BENCH_HAVE_BOX2D=1)
else()
  message(STATUS "meko bench: Box2D 2.4 not found (libbox2d-dev), its peer benchmark is skipped")
endif()
