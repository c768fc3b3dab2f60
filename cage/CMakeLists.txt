# squashpose::cage — cage topology, OBJ/OFF/PLY I/O, validation, refinement.
# Knows nothing of OpenGL, windows or the command line.
file(GLOB CAGE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(squashpose_cage STATIC ${CAGE_SOURCES})
add_library(squashpose::cage ALIAS squashpose_cage)
target_include_directories(squashpose_cage PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(squashpose_cage
  PUBLIC Eigen3::Eigen
  PRIVATE OpenSubdiv::osdCPU OpenMeshCore Threads::Threads)
squashpose_target_options(squashpose_cage)
