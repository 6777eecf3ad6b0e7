cmake_minimum_required(VERSION 3.25)
# Run at every build (not only at configure time), so `leosim --version` and run manifests name the
# commit that was actually built. configure_file leaves the header untouched when the hash is the
# same, so nothing recompiles needlessly.
execute_process(COMMAND git rev-parse --short=12 HEAD WORKING_DIRECTORY ${SOURCE_DIR}
  OUTPUT_VARIABLE LEOSIM_GIT_HASH OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT LEOSIM_GIT_HASH)
  set(LEOSIM_GIT_HASH "unknown")
endif()
execute_process(COMMAND git status --porcelain --untracked-files=no WORKING_DIRECTORY ${SOURCE_DIR}
  OUTPUT_VARIABLE dirty OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(dirty)
  string(APPEND LEOSIM_GIT_HASH "-dirty")
endif()
file(WRITE ${OUTPUT}.in "#pragma once\n#define LEOSIM_GIT_HASH \"@LEOSIM_GIT_HASH@\"\n")
configure_file(${OUTPUT}.in ${OUTPUT} @ONLY)
