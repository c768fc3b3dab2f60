# cmake -P script: copies the add-on's __init__.py from IN to OUT with the
# version of bl_info replaced by VERSION (CMake's project version, "0.1.0" ->
# (0, 1, 0)), so the zip a user installs carries the same version as the
# command, the viewer and the module. Blender reads bl_info without running
# the file, so the tuple must be written out literally.
file(READ "${IN}" text)
string(REPLACE "." ", " tuple "${VERSION}")
string(REGEX REPLACE "\"version\": \\([0-9, ]+\\)" "\"version\": (${tuple})" replaced "${text}")
if(replaced STREQUAL text AND NOT text MATCHES "\"version\": \\(${tuple}\\)")
  message(FATAL_ERROR "${IN}: no \"version\": (...) entry in bl_info to set")
endif()
file(WRITE "${OUT}" "${replaced}")
