# The tutorials: one short program per step of the API (load a scene, compile,
# evaluate a frame, refine, write OBJ, guard frames with a GoogleTest), the way OpenSubdiv's tutorials show
# theirs. This file builds them two ways: inside the squashpose build, and as a
# project of its own against an installed squashpose (find_package), which is
# how another project uses the libraries; tests/install checks the second.
cmake_minimum_required(VERSION 3.25)
if(NOT PROJECT_NAME)
  project(squashpose_tutorials LANGUAGES CXX)
  set(CMAKE_CXX_STANDARD 20)
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
  find_package(squashpose REQUIRED)
endif()

foreach(step 0_load_scene 1_compile 2_evaluate_frame 3_refine 4_write_obj)
  add_executable(tutorial_${step} tutorial_${step}.cpp)
  target_link_libraries(tutorial_${step} PRIVATE squashpose::bake)
endforeach()

# A regression test as a studio's own suite writes it: GoogleTest and
# squashpose::regression.
find_package(GTest REQUIRED)
add_executable(tutorial_5_regression_test tutorial_5_regression_test.cpp)
target_link_libraries(tutorial_5_regression_test PRIVATE squashpose::regression GTest::gtest)
