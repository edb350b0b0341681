# meko-editor: model and commands in meko_editor_lib (linked by the GUI tests), thin main.cpp.
set(CMAKE_AUTOMOC ON)
set(CMAKE_AUTORCC ON)
find_package(Eigen3 3.3 REQUIRED NO_MODULE) # the floppy-mode analysis (null space of the rigidity matrix)

file(GLOB MEKO_EDITOR_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp"
                                                "${CMAKE_CURRENT_SOURCE_DIR}/src/*.hpp")
add_library(meko_editor_lib STATIC ${MEKO_EDITOR_SOURCES})
# moc needs no other target built first: the editor compiles while meshgen is being rebuilt.
set_target_properties(meko_editor_lib PROPERTIES AUTOGEN_ORIGIN_DEPENDS OFF)
target_include_directories(meko_editor_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(meko_editor_lib PUBLIC meko::import meko::meshgen meko::palette meko::runtime Qt6::Widgets Qt6::Charts
                                             Qt6::Concurrent PRIVATE Eigen3::Eigen meko::warnings)

add_executable(meko-editor main.cpp)
target_link_libraries(meko-editor PRIVATE meko_editor_lib meko::warnings)
install(TARGETS meko-editor RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
