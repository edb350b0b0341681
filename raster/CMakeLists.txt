# meko::raster: the built-in software rasteriser (anti-aliased polygons and lines, PNG files) used for
# CLI previews, documentation pictures and golden-image tests. Not part of what a game links.
find_package(ZLIB REQUIRED)

file(GLOB MEKO_RASTER_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp")
add_library(meko_raster STATIC ${MEKO_RASTER_SOURCES})
add_library(meko::raster ALIAS meko_raster)
target_compile_features(meko_raster PUBLIC cxx_std_20)
target_include_directories(meko_raster PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(meko_raster PUBLIC meko::runtime PRIVATE meko::runtime_internal ZLIB::ZLIB meko::warnings)
