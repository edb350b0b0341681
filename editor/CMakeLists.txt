# meko-editor, split as Tiled is: a document library (the model, its undo commands, project files,
# background meshing, the import session) that needs no widgets, a widgets library (canvas, panes,
# docks, preview, main window) over it, and a thin main.cpp. The GUI tests link what they need.
set(CMAKE_AUTOMOC ON)
set(CMAKE_AUTORCC ON)

file(GLOB MEKO_EDITOR_DOCUMENT_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/document/*.cpp"
                                                         "${CMAKE_CURRENT_SOURCE_DIR}/src/document/*.hpp")
add_library(meko_editor_document STATIC ${MEKO_EDITOR_DOCUMENT_SOURCES})
# moc needs no other target built first: the editor compiles while meshgen is being rebuilt.
set_target_properties(meko_editor_document PROPERTIES AUTOGEN_ORIGIN_DEPENDS OFF)
target_include_directories(meko_editor_document PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src/document)
# The headers need Qt Core (QObject, QFutureWatcher) and Gui (QUndoStack, QImage); QtConcurrent
# only runs the jobs inside mesh_job.cpp.
target_link_libraries(meko_editor_document PUBLIC meko::import meko::meshgen meko::runtime Qt6::Core Qt6::Gui
                                           PRIVATE meko::runtime_internal Qt6::Concurrent meko::warnings)

file(GLOB MEKO_EDITOR_WIDGETS_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/widgets/*.cpp"
                                                        "${CMAKE_CURRENT_SOURCE_DIR}/src/widgets/*.hpp")
add_library(meko_editor_widgets STATIC ${MEKO_EDITOR_WIDGETS_SOURCES})
set_target_properties(meko_editor_widgets PROPERTIES AUTOGEN_ORIGIN_DEPENDS OFF)
target_include_directories(meko_editor_widgets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src/widgets)
# The headers declare widgets; the charts (the angle histogram) stay inside mesh_pane.cpp.
target_link_libraries(meko_editor_widgets PUBLIC meko_editor_document Qt6::Widgets
                                          PRIVATE meko::runtime_internal Qt6::Charts meko::palette meko::warnings)

add_executable(meko-editor main.cpp)
target_link_libraries(meko-editor PRIVATE meko_editor_widgets meko::faults meko::warnings)
install(TARGETS meko-editor RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
