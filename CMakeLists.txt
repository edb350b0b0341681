cmake_minimum_required(VERSION 3.25)
project(meko VERSION 0.1.0 DESCRIPTION "2D soft bodies from particles and springs" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

string(COMPARE EQUAL "${CMAKE_SOURCE_DIR}" "${PROJECT_SOURCE_DIR}" MEKO_IS_TOP_LEVEL)

option(MEKO_BUILD_TOOLS "Build meshgen, the meko CLI and the samples" ${MEKO_IS_TOP_LEVEL})
option(MEKO_BUILD_EDITOR "Build meko-editor (needs Qt6 Widgets and Charts)" ${MEKO_IS_TOP_LEVEL})
option(MEKO_BUILD_TESTS "Build the test suite" ${MEKO_IS_TOP_LEVEL})
option(MEKO_BUILD_BENCH "Build the benchmarks" ${MEKO_IS_TOP_LEVEL})
option(MEKO_WERROR "Treat warnings as errors" OFF)
option(MEKO_BUILD_FUZZ "Build the libFuzzer targets (clang; the fuzz preset)" OFF)

if(MEKO_IS_TOP_LEVEL)
  set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/bin")
  set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/lib")
  set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/lib")
endif()

list(APPEND CMAKE_MODULE_PATH "${PROJECT_SOURCE_DIR}/cmake")
include(GNUInstallDirs)
include(MekoWarnings)

add_subdirectory(runtime)

if(MEKO_BUILD_TOOLS)
  add_subdirectory(raster)
  add_subdirectory(palette)
  add_subdirectory(faults)
  add_subdirectory(meshgen)
  add_subdirectory(import)
  add_subdirectory(tools)
  add_subdirectory(samples)
endif()

if(MEKO_BUILD_EDITOR)
  find_package(Qt6 6.4 COMPONENTS Widgets Charts Concurrent Test QUIET)
  if(Qt6_FOUND)
    add_subdirectory(editor)
  else()
    message(WARNING "meko: Qt6 Widgets/Charts/Concurrent/Test not found, meko-editor is not built. "
                    "Install them with scripts/install-deps, or configure with -DMEKO_BUILD_EDITOR=OFF.")
    set(MEKO_BUILD_EDITOR OFF)
  endif()
endif()

if(MEKO_BUILD_BENCH OR MEKO_BUILD_TESTS)
  add_subdirectory(tests/fixtures) # what tests and benchmarks share
endif()

if(MEKO_BUILD_BENCH)
  add_subdirectory(bench) # before tests/, whose bench tests need its targets
endif()

if(MEKO_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(MEKO_BUILD_FUZZ OR MEKO_BUILD_TESTS)
  add_subdirectory(tests/fuzz)
endif()

include(MekoInstall)
