# GoogleTest suites, one per header or concept, grouped by the folder they test.
find_package(GTest REQUIRED)
include(GoogleTest)

set(SQUASHPOSE_TEST_DATA "${CMAKE_CURRENT_SOURCE_DIR}" CACHE INTERNAL "")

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
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

foreach(area cage deformer cli viewer)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt")
    add_subdirectory(${area})
  endif()
endforeach()
