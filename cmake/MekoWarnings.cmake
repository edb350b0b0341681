# meko::warnings: the project's warning flags, linked PRIVATE by every meko target; each compiler
# gets its own spelling (GCC and Clang share theirs, MSVC has /W4).
add_library(meko_warnings INTERFACE)
add_library(meko::warnings ALIAS meko_warnings)
set(MEKO_GNU_LIKE "$<CXX_COMPILER_ID:GNU,Clang,AppleClang>")
target_compile_options(meko_warnings INTERFACE
  "$<${MEKO_GNU_LIKE}:-Wall;-Wextra;-Wpedantic;-Wshadow;-Wconversion;-Wno-sign-conversion;-Wnon-virtual-dtor>"
  "$<${MEKO_GNU_LIKE}:-Wold-style-cast;-Woverloaded-virtual;-Wnull-dereference;-Wimplicit-fallthrough>"
  "$<$<AND:${MEKO_GNU_LIKE},$<BOOL:${MEKO_WERROR}>>:-Werror>"
  "$<$<CXX_COMPILER_ID:MSVC>:/W4>"
  "$<$<AND:$<CXX_COMPILER_ID:MSVC>,$<BOOL:${MEKO_WERROR}>>:/WX>")
