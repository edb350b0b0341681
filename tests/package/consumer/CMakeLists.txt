# A game's view of meko: find the installed package and link meko::runtime alone.
cmake_minimum_required(VERSION 3.25)
project(meko_consumer LANGUAGES CXX)
find_package(meko 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE meko::runtime)
