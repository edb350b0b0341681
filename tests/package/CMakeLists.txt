# The installed package is itself tested: install meko into a temporary prefix, then configure and
# build a consumer project with find_package(meko), run it, and check what it links.
set(prefix "${CMAKE_CURRENT_BINARY_DIR}/prefix")
add_test(NAME package.install
         COMMAND ${CMAKE_COMMAND} --install ${PROJECT_BINARY_DIR} --prefix ${prefix})
set_tests_properties(package.install PROPERTIES FIXTURES_SETUP meko_installed LABELS unit)

add_test(NAME package.find_package
         COMMAND ${CMAKE_CTEST_COMMAND}
                 --build-and-test ${CMAKE_CURRENT_SOURCE_DIR}/consumer ${CMAKE_CURRENT_BINARY_DIR}/consumer
                 --build-generator Ninja
                 --build-options -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=${CMAKE_BUILD_TYPE}
                                 "-DCMAKE_CXX_FLAGS=${CMAKE_CXX_FLAGS}"
                                 "-DCMAKE_EXE_LINKER_FLAGS=${CMAKE_EXE_LINKER_FLAGS}"
                 --test-command consumer ${CMAKE_CURRENT_BINARY_DIR}/consumer/triangle.meko)
set_tests_properties(package.find_package PROPERTIES FIXTURES_REQUIRED meko_installed
                                                     FIXTURES_SETUP meko_consumer LABELS unit)

add_test(NAME package.runtime_links_std_only
         COMMAND ${CMAKE_COMMAND} -DBINARY=${CMAKE_CURRENT_BINARY_DIR}/consumer/consumer
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_ldd.cmake)
set_tests_properties(package.runtime_links_std_only PROPERTIES FIXTURES_REQUIRED meko_consumer LABELS unit)

add_test(NAME package.runtime_headers_std_only
         COMMAND ${CMAKE_COMMAND} -DRUNTIME_DIR=${PROJECT_SOURCE_DIR}/runtime
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_runtime_includes.cmake)
set_tests_properties(package.runtime_headers_std_only PROPERTIES LABELS unit)
