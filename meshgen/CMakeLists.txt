# meko::meshgen: hulls to baked assets. CGAL is PRIVATE so -frounding-math never reaches the runtime.
set(CGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE TRUE)
find_package(CGAL 5.5 REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE) # NO_MODULE: CGAL's FindEigen3 hides Eigen3::Eigen
find_package(nlohmann_json 3.10 REQUIRED)
find_package(Spectra 1.0 REQUIRED PATHS /usr/share/spectra/cmake) # Lanczos for the stable time step

file(GLOB MEKO_MESHGEN_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp")
add_library(meko_meshgen STATIC ${MEKO_MESHGEN_SOURCES})
add_library(meko::meshgen ALIAS meko_meshgen)
target_include_directories(meko_meshgen PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                        PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(meko_meshgen PUBLIC meko::runtime
                                   PRIVATE meko::runtime_internal CGAL::CGAL Eigen3::Eigen Spectra::Spectra nlohmann_json::nlohmann_json
                                           meko::warnings)
# Eigen at -O0 is tens of times slower; the metrics' linear algebra stays optimised in Debug builds
# so that the test suite (which measures every sample) runs in seconds.
# Optimised, GCC's -Wnull-dereference fires inside CGAL's Compact_container and Eigen's sparse
# storage (false positives on inlined third-party headers), so it is silenced for the files that
# include them.
set_source_files_properties(src/cdt_mesh.cpp src/refined_mesh.cpp src/hull_validation.cpp
                            PROPERTIES COMPILE_OPTIONS "$<$<CXX_COMPILER_ID:GNU>:-Wno-null-dereference>")
set_source_files_properties(src/rigidity.cpp src/stable_step.cpp
                            PROPERTIES COMPILE_OPTIONS "$<$<CONFIG:Debug>:-O2>;$<$<CXX_COMPILER_ID:GNU>:-Wno-null-dereference>")
