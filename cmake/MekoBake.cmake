# meko_bake(): bake hull sources into assets as part of a game's build, with the meko tool of the
# installed package (the imported executable meko::meko).
#
#   meko_bake(TARGET game
#             HULLS hulls/blob.hull.json hulls/star.hull.json
#             [ALGORITHM greedy|cdt|cdt-hull|refined|all-pairs ...]   default greedy
#             [FORMAT binary|json|both]                                 default binary
#             [OUTPUT_DIR dir]                                          default ${CMAKE_CURRENT_BINARY_DIR}/meko-assets
#             [OPTIONS --min-angle 20 ...]                              more `meko bake` flags
#             [OUTPUTS var])                                            receives the asset paths
#
# Each hull gets a build rule that runs `meko bake` for it; the rule reruns only when that hull
# file, its picture (a textured hull's "texture.image") or the meko executable changes. A textured
# hull's picture is copied beside its assets as <name>.<extension>, the name the assets refer to:
# package the assets and their pictures together. TARGET depends on every asset. An asset is named after the
# hull's "name" field (<name>.<algorithm>.meko / .meko.json), read when CMake configures; editing a
# hull file re-runs the configure step so that a renamed hull is followed.
function(meko_bake)
  cmake_parse_arguments(ARG "" "TARGET;FORMAT;OUTPUT_DIR;OUTPUTS" "HULLS;ALGORITHM;OPTIONS" ${ARGN})
  if(ARG_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "meko_bake: unknown arguments: ${ARG_UNPARSED_ARGUMENTS}")
  endif()
  if(NOT ARG_TARGET OR NOT TARGET ${ARG_TARGET})
    message(FATAL_ERROR "meko_bake: TARGET must name an existing target (got '${ARG_TARGET}')")
  endif()
  if(NOT ARG_HULLS)
    message(FATAL_ERROR "meko_bake: no HULLS given")
  endif()
  if(NOT TARGET meko::meko)
    message(FATAL_ERROR "meko_bake: this meko package has no meko executable (built with MEKO_BUILD_TOOLS=OFF)")
  endif()
  if(NOT ARG_ALGORITHM)
    set(ARG_ALGORITHM greedy)
  endif()
  if(NOT ARG_FORMAT)
    set(ARG_FORMAT binary)
  endif()
  if(NOT ARG_FORMAT MATCHES "^(binary|json|both)$")
    message(FATAL_ERROR "meko_bake: FORMAT must be binary, json or both (got '${ARG_FORMAT}')")
  endif()
  if(NOT ARG_OUTPUT_DIR)
    set(ARG_OUTPUT_DIR "${CMAKE_CURRENT_BINARY_DIR}/meko-assets")
  endif()
  cmake_path(ABSOLUTE_PATH ARG_OUTPUT_DIR BASE_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")

  set(suffixes "")
  if(ARG_FORMAT STREQUAL "binary" OR ARG_FORMAT STREQUAL "both")
    list(APPEND suffixes ".meko")
  endif()
  if(ARG_FORMAT STREQUAL "json" OR ARG_FORMAT STREQUAL "both")
    list(APPEND suffixes ".meko.json")
  endif()
  set(algorithm_flags "")
  foreach(algorithm IN LISTS ARG_ALGORITHM)
    list(APPEND algorithm_flags -a ${algorithm})
  endforeach()

  set(all_outputs "")
  foreach(hull IN LISTS ARG_HULLS)
    cmake_path(ABSOLUTE_PATH hull BASE_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}")
    _meko_hull_name("${hull}" name)
    _meko_hull_picture("${hull}" picture)
    set(outputs "")
    set(depends "${hull}")
    set(byproducts "")
    if(picture)
      list(APPEND depends "${picture}")
      cmake_path(GET picture EXTENSION LAST_ONLY extension)
      list(APPEND byproducts "${ARG_OUTPUT_DIR}/${name}${extension}")
    endif()
    foreach(algorithm IN LISTS ARG_ALGORITHM)
      foreach(suffix IN LISTS suffixes)
        list(APPEND outputs "${ARG_OUTPUT_DIR}/${name}.${algorithm}${suffix}")
      endforeach()
    endforeach()
    add_custom_command(
      OUTPUT ${outputs}
      COMMAND meko::meko bake "${hull}" ${algorithm_flags} --format ${ARG_FORMAT} -o "${ARG_OUTPUT_DIR}" ${ARG_OPTIONS}
      DEPENDS ${depends} "$<TARGET_FILE:meko::meko>"
      BYPRODUCTS ${byproducts}
      COMMENT "meko bake ${name} (${ARG_ALGORITHM})"
      VERBATIM)
    list(APPEND all_outputs ${outputs})
  endforeach()

  add_custom_target(${ARG_TARGET}_meko_assets DEPENDS ${all_outputs})
  add_dependencies(${ARG_TARGET} ${ARG_TARGET}_meko_assets)
  if(ARG_OUTPUTS)
    set(${ARG_OUTPUTS} ${all_outputs} PARENT_SCOPE)
  endif()
endfunction()

# The absolute path of a hull's picture (its "texture.image", relative to the hull file), or empty.
function(_meko_hull_picture hull out)
  file(READ "${hull}" text)
  string(JSON image ERROR_VARIABLE error GET "${text}" texture image)
  if(error OR image STREQUAL "")
    set(${out} "" PARENT_SCOPE)
    return()
  endif()
  cmake_path(GET hull PARENT_PATH folder)
  cmake_path(APPEND folder "${image}" OUTPUT_VARIABLE picture)
  cmake_path(NORMAL_PATH picture)
  set(${out} "${picture}" PARENT_SCOPE)
endfunction()

# Reads the "name" field of a .hull.json file into `out`; the file becomes a configure dependency.
function(_meko_hull_name hull out)
  if(NOT EXISTS "${hull}")
    message(FATAL_ERROR "meko_bake: ${hull}: no such hull file")
  endif()
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${hull}")
  file(READ "${hull}" text)
  string(JSON name ERROR_VARIABLE error GET "${text}" name)
  if(error OR name STREQUAL "")
    message(FATAL_ERROR "meko_bake: ${hull}: cannot read the hull's name: ${error}")
  endif()
  set(${out} "${name}" PARENT_SCOPE)
endfunction()
