# CLI tests run the real `meko` binary and check its outputs and exit codes.
meko_add_module_tests(tools LIBS meko::runtime meko::meshgen meko::raster nlohmann_json::nlohmann_json)
foreach(t meko_tools_tests meko_tools_golden_tests meko_tools_slow_tests)
  if(TARGET ${t})
    add_dependencies(${t} meko)
    target_compile_definitions(${t} PRIVATE MEKO_CLI="$<TARGET_FILE:meko>")
  endif()
endforeach()
