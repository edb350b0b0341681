# samples/hello: a game's smallest use of meko, as its own project. It finds meko either way a game
# would: an installed package (find_package), or meko's source tree beside it (add_subdirectory with
# -DMEKO_SOURCE_DIR=path/to/meko, which builds the runtime alone).
cmake_minimum_required(VERSION 3.25)
project(meko_hello LANGUAGES CXX)
set(MEKO_SOURCE_DIR "" CACHE PATH "meko's source tree, to build it with add_subdirectory instead of find_package")
if(MEKO_SOURCE_DIR)
  add_subdirectory(${MEKO_SOURCE_DIR} meko EXCLUDE_FROM_ALL)
else()
  find_package(meko 0.1 REQUIRED)
endif()
add_executable(hello main.cpp)
target_link_libraries(hello PRIVATE meko::runtime)
