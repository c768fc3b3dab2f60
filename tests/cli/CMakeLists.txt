# Tests of the `squashpose` command, one executable per test_*.cpp. They run
# the built command (SQUASHPOSE_CLI) as a user would. Tests whose file name
# contains "blender" start Blender: they are labelled `blender` and get a
# longer timeout (`ctest -L blender` runs just them, `-LE blender` skips them).
file(GLOB CLI_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(src ${CLI_TESTS})
  get_filename_component(name ${src} NAME_WE)
  set(target cli_${name})
  if(name MATCHES "blender")
    add_executable(${target} ${src})
    target_link_libraries(${target} PRIVATE squashpose::bake GTest::gtest GTest::gtest_main)
    target_compile_definitions(${target} PRIVATE
      SQUASHPOSE_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
      SQUASHPOSE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
      SQUASHPOSE_BINARY_DIR="${PROJECT_BINARY_DIR}")
    squashpose_target_options(${target})
    gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900 LABELS blender)
  else()
    squashpose_add_test(${target} SOURCES ${src} LIBS squashpose::bake)
  endif()
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_link_libraries(${target} PRIVATE nlohmann_json::nlohmann_json)  # tests read JSON reports
  target_compile_definitions(${target} PRIVATE SQUASHPOSE_CLI="$<TARGET_FILE:squashpose>")
  add_dependencies(${target} squashpose)
endforeach()
