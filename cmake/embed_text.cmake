# Compiles a text file into the program as `const char SYMBOL[]` in namespace leo::sim, so that a
# page leosim writes can inline it without the file being installed where leosim runs.
#   leo_embed_text(TARGET SYMBOL INPUT): adds the generated source to TARGET.
# As a script (cmake -DINPUT=... -DOUTPUT=... -DSYMBOL=... -P embed_text.cmake) it writes the source.
if(CMAKE_SCRIPT_MODE_FILE)
  file(READ "${INPUT}" content)
  string(FIND "${content}" ")leosim_embedded\"" clash)
  if(NOT clash EQUAL -1)
    message(FATAL_ERROR "${INPUT} holds the raw-string delimiter )leosim_embedded\"")
  endif()
  file(WRITE "${OUTPUT}.tmp" "// Generated from ${INPUT} by cmake/embed_text.cmake.\nnamespace leo::sim {\nextern const char ${SYMBOL}[];\nconst char ${SYMBOL}[] = R\"leosim_embedded(${content})leosim_embedded\";\n}  // namespace leo::sim\n")
  file(RENAME "${OUTPUT}.tmp" "${OUTPUT}")
  return()
endif()

function(leo_embed_text target symbol input)
  set(output "${CMAKE_CURRENT_BINARY_DIR}/embedded/${symbol}.cpp")
  add_custom_command(OUTPUT "${output}"
    COMMAND ${CMAKE_COMMAND} -DINPUT=${input} -DOUTPUT=${output} -DSYMBOL=${symbol} -P ${PROJECT_SOURCE_DIR}/cmake/embed_text.cmake
    DEPENDS "${input}" "${PROJECT_SOURCE_DIR}/cmake/embed_text.cmake"
    COMMENT "Embedding ${input}" VERBATIM)
  target_sources(${target} PRIVATE "${output}")
endfunction()
