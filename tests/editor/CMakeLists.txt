# Editor GUI tests: QtTest, run under QT_QPA_PLATFORM=offscreen.
file(GLOB MEKO_EDITOR_TESTS CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp")
foreach(src IN LISTS MEKO_EDITOR_TESTS)
  get_filename_component(name ${src} NAME_WE)
  add_executable(editor_${name} ${src})
  set_target_properties(editor_${name} PROPERTIES AUTOMOC ON AUTOGEN_ORIGIN_DEPENDS OFF)
  target_link_libraries(editor_${name} PRIVATE meko_editor_lib Qt6::Test meko::warnings)
  target_compile_definitions(editor_${name} PRIVATE MEKO_SAMPLES_DIR="${PROJECT_SOURCE_DIR}/samples")
  add_test(NAME editor.${name} COMMAND editor_${name})
  set_tests_properties(editor.${name} PROPERTIES LABELS gui
    ENVIRONMENT "QT_QPA_PLATFORM=offscreen;ASAN_OPTIONS=detect_leaks=0")
endforeach()
