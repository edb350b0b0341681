# CGAL's exact kernel is a test oracle only (collision and tunneling tests); it never reaches meko_runtime.
set(CGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE TRUE CACHE BOOL "CGAL is a test oracle here; Debug builds are intended")
find_package(CGAL REQUIRED)
meko_add_module_tests(runtime LIBS meko::runtime_internal meko::fixtures nlohmann_json::nlohmann_json CGAL::CGAL)
# task_pool_test.cpp checks a private part of the runtime (runtime/src, through meko::runtime_internal).

# Counting allocations replaces the global operator new, so that test gets an executable of its own.
meko_add_test_suite(meko_runtime_allocation_tests LABEL unit SOURCES
                    "${CMAKE_CURRENT_SOURCE_DIR}/allocation/step_allocation_test.cpp" LIBS meko::runtime_internal meko::fixtures)

# GCC 12 at -O1 (the ci preset) reports a -Wmaybe-uninitialized false positive inside CGAL's
# Epic_converter (a default-constructed Segment_2 it returns with `false`), reached through the
# exact tunneling oracle.
set_source_files_properties(obstacle_spawn_test.cpp tunneling_test.cpp tunneling_slow_test.cpp car_sample_test.cpp
                            collision_moving_test.cpp
                            PROPERTIES COMPILE_OPTIONS "$<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>")

# Reliability tests (exact predicates, precision far from the origin, render outlines), one
# executable of their own so that they build apart from the physics suite.
file(GLOB MEKO_RELIABILITY_TESTS CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/reliability/*_test.cpp")
list(FILTER MEKO_RELIABILITY_TESTS EXCLUDE REGEX "_slow_test\\.cpp$")
meko_add_test_suite(meko_runtime_reliability_tests LABEL unit SOURCES ${MEKO_RELIABILITY_TESTS}
                    LIBS meko::runtime_internal meko::fixtures CGAL::CGAL)
# The soak (label slow: ctest --preset ci leaves it out; ctest --preset ci -L slow runs it).
meko_add_test_suite(meko_runtime_reliability_slow_tests LABEL slow SOURCES
                    "${CMAKE_CURRENT_SOURCE_DIR}/reliability/soak_slow_test.cpp" LIBS meko::runtime_internal meko::fixtures)
# Tracking every allocated byte replaces operator new too: the decoders' allocation bound.
meko_add_test_suite(meko_runtime_decode_allocation_tests LABEL unit SOURCES
                    "${CMAKE_CURRENT_SOURCE_DIR}/allocation/decode_allocation_test.cpp" LIBS meko::runtime_internal meko::fixtures)
# Render geometry tests that mirror runtime/src/render (drawn outlines over whole scenes).
file(GLOB MEKO_RUNTIME_RENDER_TESTS CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/render/*_test.cpp")
meko_add_test_suite(meko_runtime_render_tests LABEL unit SOURCES ${MEKO_RUNTIME_RENDER_TESTS}
                    LIBS meko::runtime_internal meko::fixtures)
# Attachments, pins, drags, tearing and plasticity (runtime/src/joints), a suite of their own.
file(GLOB MEKO_RUNTIME_JOINT_TESTS CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/joints/*_test.cpp")
meko_add_test_suite(meko_runtime_joint_tests LABEL unit SOURCES ${MEKO_RUNTIME_JOINT_TESTS}
                    LIBS meko::runtime_internal meko::fixtures)
# Contact, sensor and sleep events (runtime/src/events), with a CGAL oracle of which pairs touch.
file(GLOB MEKO_RUNTIME_EVENT_TESTS CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/events/*_test.cpp")
meko_add_test_suite(meko_runtime_event_tests LABEL unit SOURCES ${MEKO_RUNTIME_EVENT_TESTS}
                    LIBS meko::runtime_internal meko::fixtures CGAL::CGAL)
set_source_files_properties(${MEKO_RUNTIME_EVENT_TESTS}
                            PROPERTIES COMPILE_OPTIONS "$<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>")
# World queries (runtime/src/query): hand-made bodies, and the pile against CGAL's exact kernel.
file(GLOB MEKO_RUNTIME_QUERY_TESTS CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/query/*_test.cpp")
meko_add_test_suite(meko_runtime_query_tests LABEL unit SOURCES ${MEKO_RUNTIME_QUERY_TESTS}
                    LIBS meko::runtime_internal meko::fixtures CGAL::CGAL)
set_source_files_properties(query/query_oracle_test.cpp
                            PROPERTIES COMPILE_OPTIONS "$<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>")
