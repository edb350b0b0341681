# meko::import: hulls from artists' files (raster images and rendered SVG files, traced). The image
# decoder and the PNG writer of an SVG's picture (stb_image, stb_image_write), the SVG renderer
# (librsvg over cairo), the tracer (potrace) and CGAL's polyline simplification stay PRIVATE: the
# public header needs only meshgen's. Pictures are written with the runtime's atomic writes.
set(CGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE TRUE)
find_package(CGAL 5.5 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
pkg_check_modules(RSVG REQUIRED IMPORTED_TARGET librsvg-2.0>=2.52 cairo)
find_path(POTRACE_INCLUDE_DIR potracelib.h REQUIRED)
find_library(POTRACE_LIBRARY potrace REQUIRED)

file(GLOB MEKO_IMPORT_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp")
add_library(meko_import STATIC ${MEKO_IMPORT_SOURCES})
add_library(meko::import ALIAS meko_import)
target_include_directories(meko_import PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                       PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src ${POTRACE_INCLUDE_DIR})
target_link_libraries(meko_import PUBLIC meko::meshgen
                                  PRIVATE meko::runtime_internal CGAL::CGAL PkgConfig::STB PkgConfig::RSVG ${POTRACE_LIBRARY}
                                          meko::warnings)
# Optimised, GCC's -Wnull-dereference fires inside CGAL's triangulation headers (as in meshgen).
set_source_files_properties(src/simplify.cpp PROPERTIES COMPILE_OPTIONS "$<$<CXX_COMPILER_ID:GNU>:-Wno-null-dereference>")
