# One place for compiler flags every leosim target shares.
add_library(leo_warnings INTERFACE)
target_compile_options(leo_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor
  -Wold-style-cast -Wcast-align -Woverloaded-virtual -Wdouble-promotion
  -Wimplicit-fallthrough)
if(LEOSIM_SANITIZE)
  target_compile_options(leo_warnings INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
    -fno-sanitize-recover=undefined)
  target_link_options(leo_warnings INTERFACE -fsanitize=address,undefined)
endif()
