# Viewer tests. test_*.cpp: the GPU-free logic (camera, selection, tools, undo,
# timeline, session), one executable each, run by ctest directly.
# window_test_*.cpp: drive the real squashpose-viewer under Xvfb (screenshots,
# X input through xdotool); each file's tests are registered one by one with
# ctest by name, run inside `xvfb-run`.
if(NOT TARGET squashpose::viewer_core)
  return()
endif()

file(GLOB VIEWER_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(src ${VIEWER_TESTS})
  get_filename_component(name ${src} NAME_WE)
  squashpose_add_test(viewer_${name} SOURCES ${src} LIBS squashpose::viewer_core)
  target_include_directories(viewer_${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
endforeach()
