# meko_bake() re-bakes only what changed: configures a copy of bake_consumer/ against the installed
# package (PREFIX) in WORK, builds it, then checks that a second build bakes nothing, that touching
# one hull re-bakes that hull only, that touching the textured hull's picture re-bakes that hull and
# copies the picture beside its asset, and that touching the meko executable re-bakes both.
# Also given: SOURCE (bake_consumer/), BUILD_TYPE, CXX_FLAGS, LINKER_FLAGS.
file(REMOVE_RECURSE "${WORK}")
file(COPY "${SOURCE}/" DESTINATION "${WORK}/src")

function(run what)
  execute_process(COMMAND ${ARGN} OUTPUT_VARIABLE out ERROR_VARIABLE err RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} failed (${rc}):\n${out}\n${err}")
  endif()
  set(output "${out}${err}" PARENT_SCOPE)
endfunction()

function(build expect_baked)
  run("build" ${CMAKE_COMMAND} --build "${WORK}/build")
  foreach(hull jelly wedge)
    string(FIND "${output}" "meko bake ${hull} " at)
    list(FIND expect_baked ${hull} expected)
    if(expected EQUAL -1 AND NOT at EQUAL -1)
      message(FATAL_ERROR "${hull} was re-baked though neither it nor meko changed:\n${output}")
    elseif(NOT expected EQUAL -1 AND at EQUAL -1)
      message(FATAL_ERROR "${hull} was not baked:\n${output}")
    endif()
  endforeach()
  message(STATUS "baked [${expect_baked}] as expected")
endfunction()

run("configure" ${CMAKE_COMMAND} -S "${WORK}/src" -B "${WORK}/build" -G Ninja "-DCMAKE_PREFIX_PATH=${PREFIX}"
    "-DCMAKE_BUILD_TYPE=${BUILD_TYPE}" "-DCMAKE_CXX_FLAGS=${CXX_FLAGS}" "-DCMAKE_EXE_LINKER_FLAGS=${LINKER_FLAGS}")
build("jelly;wedge")
foreach(asset jelly.cdt.meko wedge.cdt.meko jelly.png)
  if(NOT EXISTS "${WORK}/build/assets/${asset}")
    message(FATAL_ERROR "the build did not write assets/${asset}")
  endif()
endforeach()
build("")
# Time must pass before the touch, so that the touched file is newer than the outputs on a file
# system with one-second file times. A lower bound: a slow or loaded machine only waits longer.
execute_process(COMMAND ${CMAKE_COMMAND} -E sleep 1.1)
file(TOUCH "${WORK}/src/hulls/wedge.hull.json")
build("wedge")
build("")
execute_process(COMMAND ${CMAKE_COMMAND} -E sleep 1.1)
file(TOUCH "${WORK}/src/hulls/jelly.png")
build("jelly")
build("")
execute_process(COMMAND ${CMAKE_COMMAND} -E sleep 1.1)
file(TOUCH "${PREFIX}/bin/meko")
build("jelly;wedge")
