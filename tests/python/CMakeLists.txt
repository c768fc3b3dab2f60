# The Python module's tests, under Debian's python3 (the interpreter the
# module is built for), one ctest test per file; under the sanitizers with
# their runtime preloaded (tests/CMakeLists.txt).
set(python_environment ${SQUASHPOSE_PYTHON_TEST_ENVIRONMENT} "SQUASHPOSE_SOURCE_DIR=${PROJECT_SOURCE_DIR}")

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
