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
                                 -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER}
                                 "-DCMAKE_CXX_FLAGS=${CMAKE_CXX_FLAGS}"
                                 "-DCMAKE_EXE_LINKER_FLAGS=${CMAKE_EXE_LINKER_FLAGS}"
                 --test-command consumer ${CMAKE_CURRENT_BINARY_DIR}/consumer/triangle.meko)
set_tests_properties(package.find_package PROPERTIES FIXTURES_REQUIRED meko_installed
                                                     FIXTURES_SETUP meko_consumer LABELS unit)

# Exactly the twelve public headers and meko/meko.hpp are installed; nothing from runtime/src; World
# keeps only its state pointer, and the headers declare only the public API's types.
add_test(NAME package.public_headers
         COMMAND ${CMAKE_COMMAND} -DPREFIX=${prefix} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_installed_headers.cmake)
set_tests_properties(package.public_headers PROPERTIES FIXTURES_REQUIRED meko_installed LABELS unit)

add_test(NAME package.runtime_links_std_only
         COMMAND ${CMAKE_COMMAND} -DBINARY=${CMAKE_CURRENT_BINARY_DIR}/consumer/consumer
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_ldd.cmake)
set_tests_properties(package.runtime_links_std_only PROPERTIES FIXTURES_REQUIRED meko_consumer LABELS unit)

add_test(NAME package.runtime_headers_std_only
         COMMAND ${CMAKE_COMMAND} -DRUNTIME_DIR=${PROJECT_SOURCE_DIR}/runtime
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_runtime_includes.cmake)
set_tests_properties(package.runtime_headers_std_only PROPERTIES LABELS unit)

# meko::runtime_core alone: no JSON parser and no file code. The same program is built here against
# the build tree, and again against the installed package; nm must find neither in either. Built
# reading a file too (linking meko::runtime), it must be refused: the check can fail.
add_executable(meko_core_consumer core_consumer/main.cpp)
target_link_libraries(meko_core_consumer PRIVATE meko::runtime_core meko::warnings)
add_executable(meko_core_consumer_reads_files core_consumer/main.cpp)
target_compile_definitions(meko_core_consumer_reads_files PRIVATE MEKO_CORE_CONSUMER_READS_FILES)
target_link_libraries(meko_core_consumer_reads_files PRIVATE meko::runtime meko::warnings)
add_test(NAME package.runtime_core_runs COMMAND meko_core_consumer)
add_test(NAME package.runtime_core_links_no_io
         COMMAND ${CMAKE_COMMAND} -DBINARY=$<TARGET_FILE:meko_core_consumer>
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_core_symbols.cmake)
add_test(NAME package.runtime_core_check_refuses_io
         COMMAND ${CMAKE_COMMAND} -DBINARY=$<TARGET_FILE:meko_core_consumer_reads_files>
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_core_symbols.cmake)
set_tests_properties(package.runtime_core_check_refuses_io PROPERTIES
                     PASS_REGULAR_EXPRESSION "nlohmann \\([0-9]+ symbols\\).*std::filesystem \\([0-9]+ symbols\\)")
add_test(NAME package.runtime_core_find_package
         COMMAND ${CMAKE_CTEST_COMMAND}
                 --build-and-test ${CMAKE_CURRENT_SOURCE_DIR}/core_consumer ${CMAKE_CURRENT_BINARY_DIR}/core_consumer
                 --build-generator Ninja
                 --build-options -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=${CMAKE_BUILD_TYPE}
                                 -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER}
                                 "-DCMAKE_CXX_FLAGS=${CMAKE_CXX_FLAGS}"
                                 "-DCMAKE_EXE_LINKER_FLAGS=${CMAKE_EXE_LINKER_FLAGS}"
                 --test-command core_consumer)
set_tests_properties(package.runtime_core_find_package PROPERTIES FIXTURES_REQUIRED meko_installed
                                                                  FIXTURES_SETUP meko_core_consumer)
add_test(NAME package.runtime_core_installed_links_no_io
         COMMAND ${CMAKE_COMMAND} -DBINARY=${CMAKE_CURRENT_BINARY_DIR}/core_consumer/core_consumer
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_core_symbols.cmake)
set_tests_properties(package.runtime_core_installed_links_no_io PROPERTIES FIXTURES_REQUIRED meko_core_consumer)
set_tests_properties(package.runtime_core_runs package.runtime_core_links_no_io
                     package.runtime_core_check_refuses_io package.runtime_core_find_package
                     package.runtime_core_installed_links_no_io PROPERTIES LABELS unit)

# samples/hello, the sample docs/runtime.md quotes, built both ways a game can take meko: from the
# installed package, and from meko's source tree with add_subdirectory (the runtime alone). Either
# build drops the square onto the floor; after two seconds its centre rests above it, below 1 m.
set(hello_rests "t = 2.00 s  centre \\([-0-9.]+, 0\\.[0-9]+\\) m")
set(hello_asset "${PROJECT_SOURCE_DIR}/samples/assets/square.greedy.meko")
foreach(route IN ITEMS find_package add_subdirectory)
  if(route STREQUAL "find_package")
    set(route_option -DCMAKE_PREFIX_PATH=${prefix})
    set(route_fixture meko_installed)
  else()
    set(route_option -DMEKO_SOURCE_DIR=${PROJECT_SOURCE_DIR})
    set(route_fixture "")
  endif()
  add_test(NAME package.hello_${route}
           COMMAND ${CMAKE_CTEST_COMMAND}
                   --build-and-test ${PROJECT_SOURCE_DIR}/samples/hello ${CMAKE_CURRENT_BINARY_DIR}/hello_${route}
                   --build-generator Ninja
                   --build-options ${route_option} -DCMAKE_BUILD_TYPE=${CMAKE_BUILD_TYPE}
                                   -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER}
                                   "-DCMAKE_CXX_FLAGS=${CMAKE_CXX_FLAGS}"
                                   "-DCMAKE_EXE_LINKER_FLAGS=${CMAKE_EXE_LINKER_FLAGS}"
                   --test-command hello ${hello_asset})
  set_tests_properties(package.hello_${route} PROPERTIES FIXTURES_REQUIRED "${route_fixture}"
                                                         PASS_REGULAR_EXPRESSION "${hello_rests}" LABELS unit)
endforeach()

# What needs the meko tool (MEKO_BUILD_TOOLS).
if(TARGET meko)
  # meko_bake() from the installed package: a game whose build bakes its hulls with meko::meko, then
  # loads the assets; and a rebuild re-bakes only a changed hull (or all when meko changed).
  add_test(NAME package.meko_bake
           COMMAND ${CMAKE_CTEST_COMMAND}
                   --build-and-test ${CMAKE_CURRENT_SOURCE_DIR}/bake_consumer ${CMAKE_CURRENT_BINARY_DIR}/bake_consumer
                   --build-generator Ninja
                   --build-options -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=${CMAKE_BUILD_TYPE}
                                   "-DCMAKE_CXX_FLAGS=${CMAKE_CXX_FLAGS}"
                                   "-DCMAKE_EXE_LINKER_FLAGS=${CMAKE_EXE_LINKER_FLAGS}"
                   --test-command game ${CMAKE_CURRENT_BINARY_DIR}/bake_consumer/assets)
  set_tests_properties(package.meko_bake PROPERTIES FIXTURES_REQUIRED meko_installed RESOURCE_LOCK meko_prefix_tool
                                                    LABELS unit)

  add_test(NAME package.meko_bake_rebakes_only_changes
           COMMAND ${CMAKE_COMMAND} -DPREFIX=${prefix} -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/bake_consumer
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/bake_rebuild -DBUILD_TYPE=${CMAKE_BUILD_TYPE}
                   "-DCXX_FLAGS=${CMAKE_CXX_FLAGS}" "-DLINKER_FLAGS=${CMAKE_EXE_LINKER_FLAGS}"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/check_rebake.cmake)
  set_tests_properties(package.meko_bake_rebakes_only_changes PROPERTIES FIXTURES_REQUIRED meko_installed
                                                                        RESOURCE_LOCK meko_prefix_tool LABELS unit)

  # The shipped meko contains no benchmark peer: they live in meko-bench-peers and meko-bench-box2d-v3.
  add_test(NAME package.meko_links_no_peer
           COMMAND ${CMAKE_COMMAND} -DBINARY=$<TARGET_FILE:meko> -P ${CMAKE_CURRENT_SOURCE_DIR}/check_no_peer.cmake)
  set_tests_properties(package.meko_links_no_peer PROPERTIES LABELS unit)
endif()
