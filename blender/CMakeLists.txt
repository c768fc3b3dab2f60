# The Blender add-on as the zip a user installs (Edit > Preferences > Add-ons >
# Install): one top-level folder, the add-on's Python files with the compiled
# module beside them. `make blender-addon` builds this target; so does the
# default build, for the test that installs the zip into a fresh Blender.
file(GLOB addon_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/squashpose_blender/*.py)
# __init__.py is copied by set_addon_version.cmake, which writes CMake's
# project version into bl_info.
set(addon_init ${CMAKE_CURRENT_SOURCE_DIR}/squashpose_blender/__init__.py)
list(REMOVE_ITEM addon_sources ${addon_init})
set(addon_stage ${PROJECT_BINARY_DIR}/blender-addon)
set(SQUASHPOSE_ADDON_ZIP ${PROJECT_BINARY_DIR}/squashpose_blender.zip CACHE INTERNAL "")
add_custom_command(OUTPUT ${SQUASHPOSE_ADDON_ZIP}
  COMMAND ${CMAKE_COMMAND} -E rm -rf ${addon_stage}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${addon_stage}/squashpose_blender
  COMMAND ${CMAKE_COMMAND} -E copy ${addon_sources} ${addon_stage}/squashpose_blender/
  COMMAND ${CMAKE_COMMAND} -DIN=${addon_init} -DOUT=${addon_stage}/squashpose_blender/__init__.py
          -DVERSION=${PROJECT_VERSION} -P ${CMAKE_CURRENT_SOURCE_DIR}/set_addon_version.cmake
  COMMAND ${CMAKE_COMMAND} -E copy $<TARGET_FILE:squashpose_python> ${addon_stage}/squashpose_blender/
  COMMAND ${CMAKE_COMMAND} -E rm -f ${SQUASHPOSE_ADDON_ZIP}
  COMMAND ${CMAKE_COMMAND} -E chdir ${addon_stage}
          ${CMAKE_COMMAND} -E tar cf ${SQUASHPOSE_ADDON_ZIP} --format=zip squashpose_blender
  DEPENDS ${addon_sources} ${addon_init} ${CMAKE_CURRENT_SOURCE_DIR}/set_addon_version.cmake
          squashpose_python
  COMMENT "Blender add-on: ${SQUASHPOSE_ADDON_ZIP}"
  VERBATIM)
add_custom_target(blender_addon ALL DEPENDS ${SQUASHPOSE_ADDON_ZIP})
