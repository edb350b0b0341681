set(CGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE TRUE)
find_package(CGAL 5.5 REQUIRED)
meko_add_module_tests(meshgen LIBS meko::meshgen meko::runtime_internal CGAL::CGAL nlohmann_json::nlohmann_json)
