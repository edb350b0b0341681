# meko_add_test_suite(NAME LABEL <label> SOURCES <files...> LIBS <targets...>)
# One GoogleTest executable per module and label; every test in it carries the label.
include(GoogleTest)
function(meko_add_test_suite name)
  cmake_parse_arguments(ARG "" "LABEL" "SOURCES;LIBS" ${ARGN})
  if(NOT ARG_SOURCES)
    return()
  endif()
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main meko::warnings)
  target_compile_definitions(${name} PRIVATE
    MEKO_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data"
    MEKO_SAMPLES_DIR="${PROJECT_SOURCE_DIR}/samples"
    MEKO_BIN_DIR="${PROJECT_BINARY_DIR}/bin")
  # Listing the tests takes well under a second even under sanitizers; 60 s is 60 times that for a
  # loaded machine (the default, 5 s, is not enough margin).
  gtest_discover_tests(${name} PROPERTIES LABELS ${ARG_LABEL} DISCOVERY_TIMEOUT 60)
endfunction()

# meko_add_module_tests(MODULE LIBS <targets...>): globs tests/<module>/*_test.cpp by suffix:
#   *_golden_test.cpp -> label golden, *_slow_test.cpp -> label slow, other *_test.cpp -> unit.
function(meko_add_module_tests module)
  cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
  file(GLOB all CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp")
  set(unit "")
  set(golden "")
  set(slow "")
  foreach(f IN LISTS all)
    if(f MATCHES "_golden_test\\.cpp$")
      list(APPEND golden ${f})
    elseif(f MATCHES "_slow_test\\.cpp$")
      list(APPEND slow ${f})
    else()
      list(APPEND unit ${f})
    endif()
  endforeach()
  meko_add_test_suite(meko_${module}_tests LABEL unit SOURCES ${unit} LIBS ${ARG_LIBS})
  meko_add_test_suite(meko_${module}_golden_tests LABEL golden SOURCES ${golden} LIBS ${ARG_LIBS})
  meko_add_test_suite(meko_${module}_slow_tests LABEL slow SOURCES ${slow} LIBS ${ARG_LIBS})
endfunction()
