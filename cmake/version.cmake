# The git hash is baked in at configure time so `leosim --version` and run manifests can name the
# exact source a result came from.
execute_process(COMMAND git rev-parse --short=12 HEAD
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR} OUTPUT_VARIABLE LEOSIM_GIT_HASH
  OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT LEOSIM_GIT_HASH)
  set(LEOSIM_GIT_HASH "unknown")
endif()
execute_process(COMMAND git status --porcelain --untracked-files=no
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR} OUTPUT_VARIABLE LEOSIM_GIT_DIRTY
  OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(LEOSIM_GIT_DIRTY)
  string(APPEND LEOSIM_GIT_HASH "-dirty")
endif()
