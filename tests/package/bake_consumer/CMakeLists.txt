# A game whose build bakes its assets: meko_bake() from the installed package runs meko::meko on
# the game's hulls; the game loads the baked assets with meko::runtime.
cmake_minimum_required(VERSION 3.25)
project(meko_bake_consumer LANGUAGES CXX)
find_package(meko 0.1 REQUIRED)

set(MEKO_HULL_DIR "${CMAKE_CURRENT_SOURCE_DIR}/hulls" CACHE PATH "where the game's hulls are")
add_executable(game main.cpp)
target_link_libraries(game PRIVATE meko::runtime)
meko_bake(TARGET game
          HULLS "${MEKO_HULL_DIR}/jelly.hull.json" "${MEKO_HULL_DIR}/wedge.hull.json"
          ALGORITHM cdt
          FORMAT binary
          OUTPUT_DIR "${CMAKE_CURRENT_BINARY_DIR}/assets"
          OUTPUTS baked)
list(LENGTH baked count)
message(STATUS "meko_bake: ${count} asset(s): ${baked}")
