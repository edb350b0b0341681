# meko::palette: the colours of spring kinds, one table shared by meko-editor, `meko bake --preview`
# and the OpenGL viewer, so that a kind looks the same everywhere. Header only, standard library.
add_library(meko_palette INTERFACE)
add_library(meko::palette ALIAS meko_palette)
target_include_directories(meko_palette INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(meko_palette INTERFACE meko::runtime)
