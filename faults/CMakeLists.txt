# meko::faults: kill points for the fault tests. The meko and meko-editor programs install one when
# MEKO_KILL_AT says so; the process then kills itself (SIGKILL) at that point of an atomic write.
# Not part of what a game links: the runtime only offers the observer these use.
add_library(meko_faults STATIC src/kill_point.cpp)
add_library(meko::faults ALIAS meko_faults)
target_compile_features(meko_faults PUBLIC cxx_std_20)
target_include_directories(meko_faults PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(meko_faults PUBLIC meko::runtime_internal PRIVATE meko::warnings)
