# The meko CLI: no Qt, runs with no display.
find_package(CLI11 2.1 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)

file(GLOB MEKO_CLI_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
add_executable(meko ${MEKO_CLI_SOURCES})
add_executable(meko::meko ALIAS meko)
target_link_libraries(meko PRIVATE meko::faults meko::import meko::meshgen meko::palette meko::raster meko::runtime_internal CLI11::CLI11 nlohmann_json::nlohmann_json
                                   meko::warnings)
target_compile_definitions(meko PRIVATE MEKO_VERSION="${PROJECT_VERSION}") # meko --version
# Exported (meko::meko) so that meko_bake() in an installed package runs it.
install(TARGETS meko EXPORT mekoTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
