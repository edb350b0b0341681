# A game that needs no JSON and no files: find the installed package and link meko::runtime_core.
cmake_minimum_required(VERSION 3.25)
project(meko_core_consumer LANGUAGES CXX)
find_package(meko 0.1 REQUIRED)
add_executable(core_consumer main.cpp)
target_link_libraries(core_consumer PRIVATE meko::runtime_core)
