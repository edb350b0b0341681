# CLI tests run the real `meko` binary and check its outputs and exit codes.
meko_add_module_tests(tools LIBS meko::runtime_internal meko::meshgen meko::raster nlohmann_json::nlohmann_json)
foreach(t meko_tools_tests meko_tools_golden_tests meko_tools_slow_tests)
  if(TARGET ${t})
    add_dependencies(${t} meko)
    target_compile_definitions(${t} PRIVATE MEKO_CLI="$<TARGET_FILE:meko>")
  endif()
endforeach()

# Fault tests (SIGKILL at each point of a write and from outside, full disk, read-only folder,
# output path that is a folder) against the real `meko` binary, in an executable of their own.
meko_add_test_suite(meko_tools_fault_tests LABEL unit SOURCES
                    "${CMAKE_CURRENT_SOURCE_DIR}/faults/cli_faults_test.cpp"
                    LIBS meko::faults meko::runtime_internal)
add_dependencies(meko_tools_fault_tests meko)
target_compile_definitions(meko_tools_fault_tests PRIVATE MEKO_CLI="$<TARGET_FILE:meko>")
