# The Blender add-on's tests, each a script run by headless Blender
# (`blender -b --factory-startup`), label `blender`. The add-on is loaded from
# the source tree and the module from the build tree.
find_program(BLENDER_EXECUTABLE blender)
if(NOT BLENDER_EXECUTABLE)
  message(STATUS "blender not found: the add-on's tests are not registered (scripts/bootstrap installs it)")
  return()
endif()
file(GLOB blender_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.py)
foreach(file ${blender_tests})
  get_filename_component(name ${file} NAME_WE)
  add_test(NAME blender_${name}
           COMMAND ${BLENDER_EXECUTABLE} -b --factory-startup --python-exit-code 1 --python ${file}
                   -- $<TARGET_FILE:squashpose> ${CMAKE_CURRENT_BINARY_DIR}/${name})
  set_tests_properties(blender_${name} PROPERTIES
    ENVIRONMENT "SQUASHPOSE_PYTHON_PATH=${SQUASHPOSE_PYTHON_MODULE_DIR};SQUASHPOSE_ADDON_DIR=${PROJECT_SOURCE_DIR}/blender;PYTHONDONTWRITEBYTECODE=1"
    LABELS blender TIMEOUT 1200 FAIL_REGULAR_EXPRESSION "^FAIL ")
endforeach()
