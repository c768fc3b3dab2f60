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

# Undo needs a window: Blender with its interface, under Xvfb.
find_program(SQUASHPOSE_XVFB_RUN xvfb-run)
if(SQUASHPOSE_XVFB_RUN)
  add_test(NAME blender_window_undo
           COMMAND ${SQUASHPOSE_XVFB_RUN} -a ${BLENDER_EXECUTABLE} --factory-startup --python-exit-code 1
                   --python ${CMAKE_CURRENT_SOURCE_DIR}/window_undo.py
                   -- $<TARGET_FILE:squashpose> ${CMAKE_CURRENT_BINARY_DIR}/window_undo)
  set_tests_properties(blender_window_undo PROPERTIES
    ENVIRONMENT "SQUASHPOSE_PYTHON_PATH=${SQUASHPOSE_PYTHON_MODULE_DIR};SQUASHPOSE_ADDON_DIR=${PROJECT_SOURCE_DIR}/blender;PYTHONDONTWRITEBYTECODE=1"
    LABELS blender TIMEOUT 600 FAIL_REGULAR_EXPRESSION "^FAIL ")
endif()

# The zip a user installs (blender/CMakeLists.txt), into a fresh user folder,
# enabled, one solve: the add-on and the module come from the zip alone.
add_test(NAME blender_addon_zip_install
         COMMAND ${BLENDER_EXECUTABLE} -b --factory-startup --python-exit-code 1
                 --python ${CMAKE_CURRENT_SOURCE_DIR}/addon_zip_install.py
                 -- $<TARGET_FILE:squashpose> ${CMAKE_CURRENT_BINARY_DIR}/addon_zip_install/out ${SQUASHPOSE_ADDON_ZIP})
set(addon_user ${CMAKE_CURRENT_BINARY_DIR}/addon_zip_install)
add_test(NAME blender_addon_zip_fresh_user COMMAND ${CMAKE_COMMAND} -E rm -rf ${addon_user})
set_tests_properties(blender_addon_zip_fresh_user PROPERTIES LABELS blender FIXTURES_SETUP blender_fresh_user)
set_tests_properties(blender_addon_zip_install PROPERTIES FIXTURES_REQUIRED blender_fresh_user
  ENVIRONMENT "BLENDER_USER_SCRIPTS=${addon_user}/user-scripts;BLENDER_USER_CONFIG=${addon_user}/user-config;PYTHONDONTWRITEBYTECODE=1"
  LABELS blender TIMEOUT 1200 FAIL_REGULAR_EXPRESSION "^FAIL ")
