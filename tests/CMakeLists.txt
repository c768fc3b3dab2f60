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
