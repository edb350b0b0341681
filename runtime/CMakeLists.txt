# meko::runtime: what a game links. Public headers use only the C++ standard library;
# nlohmann-json is header-only and used inside .cpp files only.
find_package(nlohmann_json 3.10 REQUIRED)
find_package(Threads REQUIRED) # the step's worker threads (WorldDef::workers)

file(GLOB_RECURSE MEKO_RUNTIME_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp")
add_library(meko_runtime STATIC ${MEKO_RUNTIME_SOURCES})
add_library(meko::runtime ALIAS meko_runtime)
set_target_properties(meko_runtime PROPERTIES EXPORT_NAME runtime OUTPUT_NAME meko_runtime
                                              POSITION_INDEPENDENT_CODE ON)
target_compile_features(meko_runtime PUBLIC cxx_std_20)
target_include_directories(meko_runtime PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_include_directories(meko_runtime PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_include_directories(meko_runtime SYSTEM PRIVATE
  $<TARGET_PROPERTY:nlohmann_json::nlohmann_json,INTERFACE_INCLUDE_DIRECTORIES>)
target_link_libraries(meko_runtime PRIVATE $<BUILD_INTERFACE:meko::warnings> PUBLIC Threads::Threads)
# Determinism: no fused multiply-add contraction, so results do not depend on the compiler's choice
# (MSVC's /fp:precise contracts nothing). sqrt without errno: a plain instruction, so that the
# spring and particle loops vectorise.
target_compile_options(meko_runtime PRIVATE
  "$<$<CXX_COMPILER_ID:GNU,Clang,AppleClang>:-ffp-contract=off;-fno-math-errno>"
  "$<$<CXX_COMPILER_ID:MSVC>:/fp:precise>")
# The particle boxes' min/max loops vectorise only without NaN and signed-zero semantics; that file
# tests nothing for finiteness (body_finite.cpp does, compiled normally).
set_source_files_properties(src/world/particle_bounds.cpp PROPERTIES COMPILE_OPTIONS
  "$<$<CXX_COMPILER_ID:GNU,Clang,AppleClang>:-ffinite-math-only;-fno-signed-zeros>")

# meko::runtime_internal: the runtime plus its internal headers (runtime/src/meko/internal: exact
# predicates, shape-keeping geometry, file and checksum helpers), for meshgen, raster, the editor,
# the tests and the benchmarks, as Box2D's tests reach its src/. Never installed or exported: a game
# sees only include/meko.
add_library(meko_runtime_internal INTERFACE)
add_library(meko::runtime_internal ALIAS meko_runtime_internal)
target_include_directories(meko_runtime_internal INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(meko_runtime_internal INTERFACE meko_runtime)
