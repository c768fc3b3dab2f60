# The Python module's tests, under Debian's python3 (the interpreter the
# module is built for), one ctest test per file.
set(python_environment
  "PYTHONPATH=${SQUASHPOSE_PYTHON_MODULE_DIR}"
  "SQUASHPOSE_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
  "PYTHONDONTWRITEBYTECODE=1")

# Under the sanitizers the module is instrumented and python3 is not. ASan's
# runtime must be the first library of the process, so it is preloaded (the
# compiler's own: clang's and gcc's runtimes do not mix; clang's includes
# UBSan's). CPython frees little at exit by design, so leaks are not reported
# here; every other report stops the test. PYTHONMALLOC=malloc puts Python's
# own objects on ASan's heap too, so a freed object read through a dangling
# view is a report as well.
if(SQUASHPOSE_SANITIZE)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    set(runtime_name libclang_rt.asan-${CMAKE_SYSTEM_PROCESSOR}.so)
  else()
    set(runtime_name libasan.so)
  endif()
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=${runtime_name}
                  OUTPUT_VARIABLE asan_runtime OUTPUT_STRIP_TRAILING_WHITESPACE)
  if(NOT IS_ABSOLUTE "${asan_runtime}" OR NOT EXISTS "${asan_runtime}")
    message(FATAL_ERROR "SQUASHPOSE_SANITIZE: ${CMAKE_CXX_COMPILER} has no ${runtime_name} to preload into "
                        "python3 for the module's tests (Debian: libclang-rt-14-dev for clang)")
  endif()
  list(APPEND python_environment
    "LD_PRELOAD=${asan_runtime}"
    "ASAN_OPTIONS=detect_leaks=0:halt_on_error=1:abort_on_error=1"
    "UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1"
    "PYTHONMALLOC=malloc")
endif()

file(GLOB python_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.py)
foreach(file ${python_tests})
  get_filename_component(name ${file} NAME_WE)
  add_test(NAME python_${name}
           COMMAND ${SQUASHPOSE_PYTHON_EXECUTABLE} -m unittest -v ${name}
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(python_${name} PROPERTIES
    ENVIRONMENT "${python_environment}"
    LABELS python TIMEOUT 300)
endforeach()
