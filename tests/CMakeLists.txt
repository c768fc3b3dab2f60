# GoogleTest suites, one per header or concept, grouped by the folder they test.
find_package(GTest REQUIRED)
include(GoogleTest)

set(SQUASHPOSE_TEST_DATA "${CMAKE_CURRENT_SOURCE_DIR}" CACHE INTERNAL "")
# Seconds a test may take. The sanitizers slow the refiner several times over
# (the level-6 regression shapes, catmark_pole360 the longest), so their
# builds allow three times as long.
set(SQUASHPOSE_TEST_TIMEOUT 600)
if(SQUASHPOSE_SANITIZE)
  set(SQUASHPOSE_TEST_TIMEOUT 1800)
endif()

# What python3 needs to import the module built here, for every test that
# does (label python).
set(SQUASHPOSE_PYTHON_TEST_ENVIRONMENT "PYTHONPATH=${SQUASHPOSE_PYTHON_MODULE_DIR}" "PYTHONDONTWRITEBYTECODE=1")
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
  list(APPEND SQUASHPOSE_PYTHON_TEST_ENVIRONMENT
    "LD_PRELOAD=${asan_runtime}"
    "ASAN_OPTIONS=detect_leaks=0:halt_on_error=1:abort_on_error=1"
    "UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1"
    "PYTHONMALLOC=malloc")
endif()

# squashpose_add_test(NAME SOURCES... LIBS ...): one gtest executable whose
# tests are registered with ctest one by one.
function(squashpose_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    SQUASHPOSE_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
    SQUASHPOSE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    SQUASHPOSE_BINARY_DIR="${PROJECT_BINARY_DIR}")
  squashpose_target_options(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT ${SQUASHPOSE_TEST_TIMEOUT})
endfunction()

# squashpose_add_folder_tests(AREA LIBS...): one executable per test_*.cpp of
# the folder, named AREA_test_<name>, each linking LIBS.
function(squashpose_add_folder_tests area)
  file(GLOB tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
  foreach(src ${tests})
    get_filename_component(name ${src} NAME_WE)
    squashpose_add_test(${area}_${name} SOURCES ${src} LIBS ${ARGN})
    target_include_directories(${area}_${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  endforeach()
endfunction()

# The folders mirror the libraries, bottom up.
foreach(area base cage subdiv scene deformer regression bake cli viewer python blender install)
  add_subdirectory(${area})
endforeach()
