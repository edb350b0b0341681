# The runtime, in two static libraries (docs/runtime.md, "Linking"):
# - meko::runtime_core: the world, the asset structs and their validation, the binary asset codec
#   from bytes, render geometry. The C++ standard library only: no JSON parser, no filesystem code.
# - meko::runtime: what games link, runtime_core plus src/io/: the .meko.json and .scene.json codecs
#   (nlohmann-json, header-only, inside its .cpp files only), asset and scene files, atomic writes.
# Public headers use only the C++ standard library.
find_package(nlohmann_json 3.10 REQUIRED)
find_package(Threads REQUIRED) # the step's worker threads (WorldDef::workers)

file(GLOB_RECURSE MEKO_RUNTIME_CORE_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp")
list(FILTER MEKO_RUNTIME_CORE_SOURCES EXCLUDE REGEX "/src/io/")
file(GLOB_RECURSE MEKO_RUNTIME_IO_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/io/*.cpp")

# What both libraries share: the public headers, the internal include root, warnings and the
# floating-point rules.
function(meko_runtime_library target export_name)
  add_library(${target} STATIC ${ARGN})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${export_name} OUTPUT_NAME ${target}
                                             POSITION_INDEPENDENT_CODE ON)
  target_compile_features(${target} PUBLIC cxx_std_20)
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_link_libraries(${target} PRIVATE $<BUILD_INTERFACE:meko::warnings>)
  # Determinism: no fused multiply-add contraction, so results do not depend on the compiler's
  # choice (MSVC's /fp:precise contracts nothing). sqrt without errno: a plain instruction, so that
  # the spring and particle loops vectorise.
  target_compile_options(${target} PRIVATE
    "$<$<CXX_COMPILER_ID:GNU,Clang,AppleClang>:-ffp-contract=off;-fno-math-errno>"
    "$<$<CXX_COMPILER_ID:MSVC>:/fp:precise>")
endfunction()

meko_runtime_library(meko_runtime_core runtime_core ${MEKO_RUNTIME_CORE_SOURCES})
add_library(meko::runtime_core ALIAS meko_runtime_core)
target_link_libraries(meko_runtime_core PUBLIC Threads::Threads)
# The particle boxes' min/max loops vectorise only without NaN and signed-zero semantics; that file
# tests nothing for finiteness (body_finite.cpp does, compiled normally).
set_source_files_properties(src/world/particle_bounds.cpp PROPERTIES COMPILE_OPTIONS
  "$<$<CXX_COMPILER_ID:GNU,Clang,AppleClang>:-ffinite-math-only;-fno-signed-zeros>")

meko_runtime_library(meko_runtime runtime ${MEKO_RUNTIME_IO_SOURCES})
add_library(meko::runtime ALIAS meko_runtime)
target_link_libraries(meko_runtime PUBLIC meko_runtime_core)
target_include_directories(meko_runtime SYSTEM PRIVATE
  $<TARGET_PROPERTY:nlohmann_json::nlohmann_json,INTERFACE_INCLUDE_DIRECTORIES>)

# meko::runtime_internal: the runtime plus its internal headers (runtime/src/meko/internal: exact
# predicates, shape-keeping geometry, file and checksum helpers, the guarded JSON field reader), for
# meshgen, raster, the editor, the tests and the benchmarks, as Box2D's tests reach its src/. Never
# installed or exported: a game sees only include/meko. The JSON reader's header includes
# nlohmann-json, so its include directory comes along.
add_library(meko_runtime_internal INTERFACE)
add_library(meko::runtime_internal ALIAS meko_runtime_internal)
target_include_directories(meko_runtime_internal INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(meko_runtime_internal INTERFACE meko_runtime nlohmann_json::nlohmann_json)
