cmake_minimum_required(VERSION 3.25)
project(squashpose VERSION 0.1.0 LANGUAGES CXX C)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")

option(SQUASHPOSE_BUILD_VIEWER "Build the OpenGL viewer" ON)
option(SQUASHPOSE_BUILD_TESTS "Build the test suite" ON)
option(SQUASHPOSE_BUILD_BENCH "Build the benchmarks" ON)
option(SQUASHPOSE_BUILD_PYTHON "Build the Python module and the Blender add-on zip" ON)
option(SQUASHPOSE_WERROR "Treat the project's warnings as errors (on in CI)" OFF)
option(SQUASHPOSE_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
option(SQUASHPOSE_FUZZ "Build the libFuzzer targets of fuzz/ (clang only; implies the sanitizers)" OFF)
if(SQUASHPOSE_BUILD_TESTS AND NOT SQUASHPOSE_BUILD_PYTHON)
  message(FATAL_ERROR "the test suite tests the Python module and the add-on: SQUASHPOSE_BUILD_TESTS needs SQUASHPOSE_BUILD_PYTHON")
endif()
if(SQUASHPOSE_FUZZ AND NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "SQUASHPOSE_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
endif()

include(GNUInstallDirs)
include(SquashposeTargets)

find_package(OpenSubdiv REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(TinyGLTF REQUIRED CONFIG)

# The libraries, bottom up: each folder is one target and uses only those above it.
add_subdirectory(base)      # errors, file I/O, number text, parallelFor, did-you-mean
add_subdirectory(cage)      # cage, OBJ/OFF/PLY, validation
add_subdirectory(subdiv)    # refinement and the limit surface
add_subdirectory(scene)     # the authoring data and its JSON
add_subdirectory(deformer)  # compile a scene into a Rig; evaluate per frame
add_subdirectory(regression)  # limit-surface samples, goldens and their comparison
add_subdirectory(bake)      # the bake and its writers (GLB, OBJ, CSV, PNG)
if(SQUASHPOSE_BUILD_PYTHON)
  add_subdirectory(python)    # the Python module over the libraries (pybind11)
  add_subdirectory(blender)   # the Blender add-on zip (the module inside)
endif()

# Programs on top of the libraries.
add_subdirectory(cli)
if(SQUASHPOSE_BUILD_VIEWER)
  add_subdirectory(viewer)
endif()
if(SQUASHPOSE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
  add_subdirectory(tutorials)
endif()
if(SQUASHPOSE_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(SQUASHPOSE_FUZZ)
  add_subdirectory(fuzz)
endif()

# The installable package: headers, libraries, squashposeConfig.cmake.
include(CMakePackageConfigHelpers)
set(SQUASHPOSE_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/squashpose)
install(EXPORT squashposeTargets NAMESPACE squashpose:: DESTINATION ${SQUASHPOSE_CMAKE_DIR})
configure_package_config_file(cmake/squashposeConfig.cmake.in
  ${PROJECT_BINARY_DIR}/squashposeConfig.cmake INSTALL_DESTINATION ${SQUASHPOSE_CMAKE_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/squashposeConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/squashposeConfig.cmake
              ${PROJECT_BINARY_DIR}/squashposeConfigVersion.cmake
              cmake/FindOpenSubdiv.cmake
        DESTINATION ${SQUASHPOSE_CMAKE_DIR})

# The Debian package (make package): what is installed beyond the libraries.
include(Packaging)
