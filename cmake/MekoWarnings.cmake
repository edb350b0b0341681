# meko::warnings: the project's warning flags, linked PRIVATE by every meko target.
add_library(meko_warnings INTERFACE)
add_library(meko::warnings ALIAS meko_warnings)
target_compile_options(meko_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion -Wnon-virtual-dtor
  -Wold-style-cast -Woverloaded-virtual -Wnull-dereference -Wimplicit-fallthrough
  $<$<BOOL:${MEKO_WERROR}>:-Werror>)
