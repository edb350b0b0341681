# Fuzz targets (tests/fuzz/fuzz_<name>.cpp, each defining LLVMFuzzerTestOneInput) built two ways:
# - MEKO_BUILD_FUZZ (the `fuzz` preset, clang with -fsanitize=fuzzer-no-link on every library):
#   bin/fuzz_<name>, a libFuzzer executable;
# - MEKO_BUILD_TESTS (any compiler): bin/fuzz_<name>_replay, the same function behind a main that
#   replays corpus/<name>/, run by ctest (label unit) so that a fixed crash stays fixed.
set(MEKO_FUZZ_TARGETS asset_binary asset_json scene)
if(TARGET meko::meshgen)
  list(APPEND MEKO_FUZZ_TARGETS hull mesh)
endif()
list(APPEND MEKO_FUZZ_TARGETS simulate)

function(meko_fuzz_libs name out)
  set(libs meko::runtime_internal)
  if(name STREQUAL "hull" OR name STREQUAL "mesh")
    list(APPEND libs meko::meshgen)
  endif()
  set(${out} ${libs} PARENT_SCOPE)
endfunction()

if(MEKO_BUILD_FUZZ)
  add_custom_target(fuzz)
  foreach(name IN LISTS MEKO_FUZZ_TARGETS)
    meko_fuzz_libs(${name} libs)
    add_executable(fuzz_${name} fuzz_${name}.cpp)
    target_link_libraries(fuzz_${name} PRIVATE ${libs} meko::warnings)
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
    add_dependencies(fuzz fuzz_${name})
  endforeach()
endif()

if(MEKO_BUILD_TESTS)
  foreach(name IN LISTS MEKO_FUZZ_TARGETS)
    meko_fuzz_libs(${name} libs)
    add_executable(fuzz_${name}_replay fuzz_${name}.cpp replay_main.cpp)
    target_link_libraries(fuzz_${name}_replay PRIVATE ${libs} meko::warnings)
    add_test(NAME fuzz_replay.${name}
             COMMAND fuzz_${name}_replay "${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name}")
    set_tests_properties(fuzz_replay.${name} PROPERTIES LABELS unit)
  endforeach()
endif()
