# Viewer tests. test_*.cpp: the GPU-free logic (camera, selection, tools, undo,
# timeline, session), one executable each, run by ctest directly.
# window_test_*.cpp: drive the real squashpose-viewer under Xvfb (screenshots,
# X input through xdotool); each file's tests are registered one by one with
# ctest by name, run inside `xvfb-run`.
if(NOT SQUASHPOSE_BUILD_VIEWER)
  return()
endif()

# (nlohmann-json: tests read saved scenes apart from the scene reader.)
squashpose_add_folder_tests(viewer squashpose::viewer_core nlohmann_json::nlohmann_json)

# Window tests: need the viewer executable, Xvfb and xdotool.
# scripts/bootstrap installs them.
find_program(SQUASHPOSE_XVFB_RUN xvfb-run REQUIRED)
find_program(SQUASHPOSE_XDOTOOL xdotool REQUIRED)
find_path(SQUASHPOSE_STB_IMAGE_INCLUDE stb_image.h PATHS /usr/include/stb REQUIRED)
file(GLOB VIEWER_WINDOW_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/window_test_*.cpp)
foreach(src ${VIEWER_WINDOW_TESTS})
  get_filename_component(name ${src} NAME_WE)
  add_executable(viewer_${name} ${src} window_support.cpp)
  target_link_libraries(viewer_${name} PRIVATE squashpose::viewer_core nlohmann_json::nlohmann_json GTest::gtest
    GTest::gtest_main)
  target_include_directories(viewer_${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_include_directories(viewer_${name} SYSTEM PRIVATE ${SQUASHPOSE_STB_IMAGE_INCLUDE})
  target_compile_definitions(viewer_${name} PRIVATE
    SQUASHPOSE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    SQUASHPOSE_VIEWER_EXE="$<TARGET_FILE:squashpose-viewer>")
  squashpose_target_options(viewer_${name})
  add_dependencies(viewer_${name} squashpose-viewer)
  # One ctest per TEST(...) of the file, each in its own X server.
  file(STRINGS ${src} cases REGEX "^TEST\\(")
  foreach(case ${cases})
    string(REGEX REPLACE "^TEST\\(([A-Za-z0-9_]+), *([A-Za-z0-9_]+)\\).*" "\\1.\\2" test ${case})
    add_test(NAME ${test}
      COMMAND ${SQUASHPOSE_XVFB_RUN} -a -s "-screen 0 1280x1024x24"
              $<TARGET_FILE:viewer_${name}> --gtest_filter=${test})
    set_tests_properties(${test} PROPERTIES TIMEOUT 300 LABELS "viewer;window")
    # Under the sanitizers the viewer's memory errors stop it as anywhere, but
    # its exit-time leak check is off: the X and GL libraries GLFW opens with
    # dlopen() and closes in glfwTerminate() leave allocations behind that
    # LeakSanitizer can no longer attribute (their module is gone by then), so
    # they cannot be told apart from or suppressed as theirs. The viewer's own
    # state is leak-checked by the GPU-free tests above, which run its code.
    if(SQUASHPOSE_SANITIZE)
      set_property(TEST ${test} APPEND PROPERTY ENVIRONMENT "LSAN_OPTIONS=detect_leaks=0")
    endif()
  endforeach()
endforeach()

