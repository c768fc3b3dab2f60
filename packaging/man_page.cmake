# cmake -P script: the man page of PROGRAM (named NAME) from its --help, by
# help2man, gzipped without a time stamp into OUT. For `squashpose`, every
# subcommand's own help (`squashpose help COMMAND`, the commands read from the
# usage) follows as a section COMMANDS, so the page documents every flag.
get_filename_component(out_dir ${OUT} DIRECTORY)
file(MAKE_DIRECTORY ${out_dir})
set(include_file ${out_dir}/${NAME}.h2m)
if(NAME STREQUAL "squashpose")
  set(see_also "squashpose-viewer (1)")
else()
  set(see_also "squashpose (1)")
endif()
file(WRITE ${include_file} "[SEE ALSO]\n.BR ${see_also}\n")
if(NAME STREQUAL "squashpose")
  execute_process(COMMAND ${PROGRAM} --help OUTPUT_VARIABLE usage COMMAND_ERROR_IS_FATAL ANY)
  string(REGEX MATCH "commands:\n(.*)\n\n" listing "${usage}")
  string(REGEX MATCHALL "\n  [a-z]+ " names "\n${CMAKE_MATCH_1}")
  set(section "[COMMANDS]\n")
  foreach(name ${names})
    string(STRIP "${name}" name)
    execute_process(COMMAND ${PROGRAM} help ${name} OUTPUT_VARIABLE text COMMAND_ERROR_IS_FATAL ANY)
    # roff: a backslash is \e, a leading dot or quote would be a request.
    string(REPLACE "\\" "\\e" text "${text}")
    string(REGEX REPLACE "\n([.'])" "\n\\\\&\\1" text "\n${text}")
    string(APPEND section ".SS ${name}\n.nf\n${text}\n.fi\n")
  endforeach()
  file(APPEND ${include_file} "${section}")
endif()
execute_process(COMMAND ${HELP2MAN} --no-info --no-discard-stderr --section=1
                        --name=${SUMMARY} --version-string=${VERSION} --include=${include_file}
                        --output=${out_dir}/${NAME}.1 ${PROGRAM}
                COMMAND_ERROR_IS_FATAL ANY)
execute_process(COMMAND ${GZIP} -9nf ${out_dir}/${NAME}.1 COMMAND_ERROR_IS_FATAL ANY)
