# cmake -P script: cmake/BuildCommit.cmake writes an empty commit, and does not
# fail, when git is missing (GIT_EXECUTABLE names no file) and when the source
# is not a git checkout (SOURCE_DIR /); with git and the checkout it writes one.
function(commit_written label expected_pattern)
  set(out ${WORK_DIR}/${label}.cpp)
  file(REMOVE ${out})
  execute_process(COMMAND ${CMAKE_COMMAND} ${ARGN} -DIN=${SOURCE_DIR}/base/version_commit.cpp.in -DOUT=${out}
                          -P ${SOURCE_DIR}/cmake/BuildCommit.cmake
                  RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${label}: BuildCommit.cmake failed (${rc}): ${err}")
  endif()
  file(READ ${out} text)
  if(NOT text MATCHES "return \"${expected_pattern}\";")
    message(FATAL_ERROR "${label}: expected the commit to match '${expected_pattern}', wrote:\n${text}")
  endif()
endfunction()
file(MAKE_DIRECTORY ${WORK_DIR})
commit_written(no_git "" -DSOURCE_DIR=${SOURCE_DIR} -DGIT_EXECUTABLE=${WORK_DIR}/no-such-git)
commit_written(no_checkout "" -DSOURCE_DIR=/)
find_program(GIT git)
if(GIT AND EXISTS ${SOURCE_DIR}/.git)
  commit_written(checkout "[0-9a-f]+(-dirty)?" -DSOURCE_DIR=${SOURCE_DIR})
endif()
