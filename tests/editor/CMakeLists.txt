# Editor GUI tests: QtTest, run under QT_QPA_PLATFORM=offscreen. The tests of the document library
# link only it, so that it is checked to work without Qt Widgets and Charts.
set(MEKO_EDITOR_DOCUMENT_TESTS document_test mesh_analysis_test)
file(GLOB MEKO_EDITOR_TESTS CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp")
foreach(src IN LISTS MEKO_EDITOR_TESTS)
  get_filename_component(name ${src} NAME_WE)
  add_executable(editor_${name} ${src})
  set_target_properties(editor_${name} PROPERTIES AUTOMOC ON AUTOGEN_ORIGIN_DEPENDS OFF)
  if(name IN_LIST MEKO_EDITOR_DOCUMENT_TESTS)
    target_link_libraries(editor_${name} PRIVATE meko_editor_document Qt6::Test meko::warnings)
  else()
    target_link_libraries(editor_${name} PRIVATE meko_editor_widgets meko::runtime_internal Qt6::Test meko::warnings)
  endif()
  if(name STREQUAL kill_test)
    target_link_libraries(editor_${name} PRIVATE meko::faults) # its child kills itself where told
    add_dependencies(editor_${name} meko-editor)              # and it runs the real editor's main()
    target_compile_definitions(editor_${name} PRIVATE MEKO_EDITOR="$<TARGET_FILE:meko-editor>")
  endif()
  target_compile_definitions(editor_${name} PRIVATE MEKO_SAMPLES_DIR="${PROJECT_SOURCE_DIR}/samples")
  add_test(NAME editor.${name} COMMAND editor_${name})
  set_tests_properties(editor.${name} PROPERTIES LABELS gui
    ENVIRONMENT "QT_QPA_PLATFORM=offscreen;ASAN_OPTIONS=detect_leaks=0")
endforeach()
