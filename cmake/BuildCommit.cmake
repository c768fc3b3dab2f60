# cmake -P script, run at every build: writes OUT from IN with
# SQUASHPOSE_BUILD_COMMIT set to the commit of SOURCE_DIR's checkout (12 hex
# digits, "-dirty" after it when tracked files changed), or "" when there is no
# git or no checkout (a release tarball): never a failure. configure_file
# leaves OUT untouched when the commit is the same, so nothing recompiles.
set(SQUASHPOSE_BUILD_COMMIT "")
if(NOT GIT_EXECUTABLE)
  find_program(GIT_EXECUTABLE git)
endif()
if(GIT_EXECUTABLE AND EXISTS "${GIT_EXECUTABLE}")
  execute_process(COMMAND "${GIT_EXECUTABLE}" -C "${SOURCE_DIR}" rev-parse --short=12 HEAD
                  RESULT_VARIABLE rc OUTPUT_VARIABLE commit ERROR_QUIET OUTPUT_STRIP_TRAILING_WHITESPACE)
  if(rc EQUAL 0 AND commit MATCHES "^[0-9a-f]+$")
    set(SQUASHPOSE_BUILD_COMMIT "${commit}")
    # Only a checkout of this project counts, not one that happens to hold it.
    execute_process(COMMAND "${GIT_EXECUTABLE}" -C "${SOURCE_DIR}" rev-parse --show-prefix
                    OUTPUT_VARIABLE prefix ERROR_QUIET OUTPUT_STRIP_TRAILING_WHITESPACE)
    if(NOT prefix STREQUAL "")
      set(SQUASHPOSE_BUILD_COMMIT "")
    else()
      execute_process(COMMAND "${GIT_EXECUTABLE}" -C "${SOURCE_DIR}" diff --quiet HEAD --
                      RESULT_VARIABLE dirty ERROR_QUIET)
      if(NOT dirty EQUAL 0)
        string(APPEND SQUASHPOSE_BUILD_COMMIT "-dirty")
      endif()
    endif()
  endif()
endif()
configure_file("${IN}" "${OUT}" @ONLY)
