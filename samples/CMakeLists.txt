# Sample hulls and scenes are data; the OpenGL viewer is built here when GLFW is found.
find_package(glfw3 3.3 QUIET)
find_package(OpenGL QUIET)
if(NOT glfw3_FOUND OR NOT OpenGL_FOUND)
  message(STATUS "meko: GLFW 3.3 or OpenGL not found, samples/viewer is not built (install libglfw3-dev)")
  return()
endif()

add_executable(meko-viewer viewer/main.cpp)
target_link_libraries(meko-viewer PRIVATE meko::runtime meko::raster meko::palette glfw OpenGL::GL meko::warnings)

add_executable(meko-viewer-check viewer/check_screenshot.cpp)
target_link_libraries(meko-viewer-check PRIVATE meko::raster meko::warnings)

if(MEKO_BUILD_TESTS)
  enable_testing() # the root enables testing after this folder is added
  # Headless check: run the viewer on a sample scene under Xvfb + Mesa for 90 frames and make sure the
  # screenshot shows something. Skipped (return code 77) when xvfb-run is missing.
  add_test(NAME viewer.screenshot
           COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/viewer/gui_test.sh" $<TARGET_FILE:meko-viewer>
                   $<TARGET_FILE:meko-viewer-check> "${CMAKE_CURRENT_SOURCE_DIR}/scenes/terrain.scene.json"
                   "${CMAKE_CURRENT_BINARY_DIR}/viewer-screenshot.png")
  # Leak checking is off for this test only: Mesa's GLX driver keeps small allocations until exit.
  set_tests_properties(viewer.screenshot PROPERTIES LABELS gui SKIP_RETURN_CODE 77 TIMEOUT 120
                                                    ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0")
  # The textured sample: the jellies are drawn with their picture.
  add_test(NAME viewer.sprites
           COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/viewer/gui_test.sh" $<TARGET_FILE:meko-viewer>
                   $<TARGET_FILE:meko-viewer-check> "${CMAKE_CURRENT_SOURCE_DIR}/scenes/sprites.scene.json"
                   "${CMAKE_CURRENT_BINARY_DIR}/viewer-sprites.png" --jelly)
  set_tests_properties(viewer.sprites PROPERTIES LABELS gui SKIP_RETURN_CODE 77 TIMEOUT 120
                                                 ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0")
  # The platformer: kinematic obstacles uploaded every frame, the goal sensor drawn in orange.
  add_test(NAME viewer.platformer
           COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/viewer/gui_test.sh" $<TARGET_FILE:meko-viewer>
                   $<TARGET_FILE:meko-viewer-check> "${CMAKE_CURRENT_SOURCE_DIR}/scenes/platformer.scene.json"
                   "${CMAKE_CURRENT_BINARY_DIR}/viewer-platformer.png" --sensor)
  set_tests_properties(viewer.platformer PROPERTIES LABELS gui SKIP_RETURN_CODE 77 TIMEOUT 120
                                                    ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0")
endif()
