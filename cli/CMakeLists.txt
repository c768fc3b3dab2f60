# The `squashpose` command: a thin shell over the libraries.
file(GLOB CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(squashpose ${CLI_SOURCES})
target_link_libraries(squashpose PRIVATE squashpose::cage
  $<$<TARGET_EXISTS:squashpose::deformer>:squashpose::deformer>)
squashpose_target_options(squashpose)
