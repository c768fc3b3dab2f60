# cmake -P script: the add-on zip's bl_info carries CMake's project VERSION
# as Blender's version tuple (blender/set_addon_version.cmake writes it).
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})
execute_process(COMMAND ${CMAKE_COMMAND} -E tar xf ${ZIP} WORKING_DIRECTORY ${WORK_DIR} COMMAND_ERROR_IS_FATAL ANY)
file(READ ${WORK_DIR}/squashpose_blender/__init__.py text)
string(REPLACE "." ", " tuple "${VERSION}")
string(REGEX MATCH "\"version\": \\([0-9, ]+\\)" entry "${text}")
if(NOT entry STREQUAL "\"version\": (${tuple})")
  message(FATAL_ERROR "the zip's bl_info has ${entry}, expected \"version\": (${tuple})")
endif()
message(STATUS "bl_info ${entry}")
