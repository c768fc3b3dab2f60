# squashpose-viewer, the authoring viewer. Three layers, one folder each:
#   viewer/core/ squashpose_viewer_core: camera, selection, tools, undo,
#                timeline, the editing session (Document, FrameView, Sculpt).
#                No GL, no window: unit-tested without a GPU.
#   viewer/gl/   squashpose_viewer_gl: the OpenGL 3.3 core renderer behind
#                the small interface of viewer/core/renderer.h, and PNG capture.
#   viewer/app/  the executable: GLFW window, Dear ImGui panels (one file each),
#                input mapping.
# A new source file goes into its list here (headers too, so IDEs see them).
add_library(squashpose_viewer_core STATIC
  core/cached.h
  core/camera.cpp core/camera.h
  core/controller.cpp core/controller.h
  core/document.cpp core/document.h
  core/document_save.cpp
  core/document_structure.cpp
  core/edit_state.h
  core/frame_view.cpp core/frame_view.h
  core/frame_view_shot.cpp
  core/instance_edits.cpp core/instance_edits.h
  core/mesh_volume.cpp core/mesh_volume.h
  core/motion_policy.h
  core/overlay_geometry.cpp core/overlay_geometry.h
  core/pivot.cpp core/pivot.h
  core/renderer.h
  core/sculpt.cpp core/sculpt.h
  core/sculpt_item.cpp
  core/selection.cpp core/selection.h
  core/session.cpp core/session.h
  core/stats_line.cpp core/stats_line.h
  core/status.h
  core/timeline.cpp core/timeline.h
  core/transform_tool.cpp core/transform_tool.h
  core/undo_stack.h
  core/unsaved_changes.cpp core/unsaved_changes.h
  core/view_options.h
  core/viewport_painter.cpp core/viewport_painter.h)
add_library(squashpose::viewer_core ALIAS squashpose_viewer_core)
target_include_directories(squashpose_viewer_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(squashpose_viewer_core PUBLIC squashpose::bake squashpose::deformer Eigen3::Eigen)
squashpose_target_options(squashpose_viewer_core)

# Window, GL and UI libraries, all from Debian packages (scripts/bootstrap).
find_package(glfw3 3.3 REQUIRED CONFIG)
find_path(SQUASHPOSE_IMGUI_INCLUDE imgui.h PATH_SUFFIXES imgui REQUIRED)
find_library(SQUASHPOSE_IMGUI_LIB imgui REQUIRED)
# Debian's libimgui is built against the system stb (its font packing).
find_library(SQUASHPOSE_STB_LIB stb REQUIRED)
find_path(SQUASHPOSE_GLCOREARB_INCLUDE GL/glcorearb.h REQUIRED)
# Debian ships the ImGui GLFW and OpenGL3 backends only as example sources.
find_path(SQUASHPOSE_IMGUI_BACKENDS imgui_impl_glfw.cpp
  PATHS /usr/share/doc/libimgui-dev/examples/backends NO_DEFAULT_PATH REQUIRED)

# Third-party sources: compiled as they are, without the project's -Werror.
add_library(squashpose_imgui_backends STATIC
  ${SQUASHPOSE_IMGUI_BACKENDS}/imgui_impl_glfw.cpp
  ${SQUASHPOSE_IMGUI_BACKENDS}/imgui_impl_opengl3.cpp)
target_include_directories(squashpose_imgui_backends SYSTEM PUBLIC
  ${SQUASHPOSE_IMGUI_INCLUDE} ${SQUASHPOSE_IMGUI_INCLUDE}/backends)
# Under the sanitizers they are instrumented too, except for UBSan's bounds
# check: Debian's imgui_impl_opengl3_loader.h lists 54 function names for its
# 53-slot table (union GL3WProcs) and fills it one index past the array, into
# the union's other member. Not ours to fix; the rest is still checked.
if(SQUASHPOSE_SANITIZE)
  target_compile_options(squashpose_imgui_backends PRIVATE -fsanitize=address,undefined
    -fno-sanitize=bounds -fno-sanitize-recover=all -fno-omit-frame-pointer)
endif()
# Our backend objects come first on the link line, so the copies inside
# Debian's libimgui.a are never pulled in.
target_link_libraries(squashpose_imgui_backends PUBLIC ${SQUASHPOSE_IMGUI_LIB} ${SQUASHPOSE_STB_LIB} glfw ${CMAKE_DL_LIBS})

add_library(squashpose_viewer_gl STATIC
  gl/frame_target.cpp gl/frame_target.h
  gl/gl_api.cpp gl/gl_api.h
  gl/gl_renderer.cpp gl/gl_renderer.h
  gl/shader.cpp gl/shader.h)
add_library(squashpose::viewer_gl ALIAS squashpose_viewer_gl)
target_include_directories(squashpose_viewer_gl SYSTEM PUBLIC ${SQUASHPOSE_GLCOREARB_INCLUDE})
target_link_libraries(squashpose_viewer_gl PUBLIC squashpose::viewer_core glfw)
squashpose_target_options(squashpose_viewer_gl)

add_executable(squashpose-viewer
  app/app_options.cpp app/app_options.h
  app/carrier_panel.cpp app/carrier_panel.h
  app/channels_panel.cpp app/channels_panel.h
  app/display_panel.cpp app/display_panel.h
  app/file_dialogs.cpp app/file_dialogs.h
  app/imgui_helpers.h
  app/instances_panel.cpp app/instances_panel.h
  app/item_panel.cpp app/item_panel.h
  app/key_map.cpp app/key_map.h
  app/layers_panel.cpp app/layers_panel.h
  app/main.cpp
  app/menu_bar.cpp app/menu_bar.h
  app/panels.cpp app/panels.h
  app/pose_space_panel.cpp app/pose_space_panel.h
  app/sculpt_panel.cpp app/sculpt_panel.h
  app/shot_panel.cpp app/shot_panel.h
  app/viewer_app.cpp app/viewer_app.h
  app/viewport_overlays.cpp app/viewport_overlays.h
  app/widget_hooks.cpp app/widget_hooks.h)
target_link_libraries(squashpose-viewer PRIVATE squashpose::viewer_gl squashpose_imgui_backends
  Threads::Threads)
squashpose_target_options(squashpose-viewer)
install(TARGETS squashpose-viewer RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
