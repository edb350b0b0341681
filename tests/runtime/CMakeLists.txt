meko_add_module_tests(runtime LIBS meko::runtime nlohmann_json::nlohmann_json)
