# Fails unless the installed runtime headers (PREFIX/include/meko, meshgen and raster are not
# installed) are the seven public headers plus the umbrella meko.hpp, with no internal header.
set(expected asset.hpp error.hpp meko.hpp obstacle.hpp render_geometry.hpp scene.hpp vec2.hpp world.hpp)
file(GLOB_RECURSE installed RELATIVE "${PREFIX}/include/meko" "${PREFIX}/include/meko/*")
list(SORT installed)
if(NOT installed STREQUAL expected)
  string(REPLACE ";" " " got "${installed}")
  string(REPLACE ";" " " want "${expected}")
  message(FATAL_ERROR "installed headers under ${PREFIX}/include/meko are: ${got}\nexpected: ${want}")
endif()
# The umbrella includes every other public header.
file(READ "${PREFIX}/include/meko/meko.hpp" umbrella)
foreach(header IN LISTS expected)
  if(NOT header STREQUAL "meko.hpp" AND NOT umbrella MATCHES "#include \"meko/${header}\"")
    message(FATAL_ERROR "meko/meko.hpp does not include meko/${header}")
  endif()
endforeach()
list(LENGTH installed n)
message(STATUS "${n} headers installed: the 7 public ones and meko.hpp")
