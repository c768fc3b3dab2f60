# squashpose::scene — the authoring half: the Scene a user edits (cage,
# animation, layers of pose instances), its JSON reader and writer, the keys
# the format allows, point files and per-vertex frame files.
squashpose_add_library(scene
  SOURCES
    frame_range.cpp
    json_format.cpp
    json_reader.cpp
    names.cpp
    per_vertex_files.cpp
    point_file.cpp
    pose_dimensions.cpp
    scene_edits.cpp
    scene_keys.cpp
    scene_read_animation.cpp
    scene_read_instances.cpp
    scene_read_layers.cpp
    scene_read_output.cpp
    scene_read_pose.cpp
    scene_reader.cpp
    scene_validation.cpp
    scene_validation_gltf.cpp
    scene_validation_layers.cpp
    scene_writer.cpp
    starter_scene.cpp
    # private headers
    json_format.h
    json_reader.h
    scene_problems.h
    scene_reader.h
  PUBLIC_HEADERS
    frame_range.h
    names.h
    per_vertex_files.h
    point_file.h
    pose_dimensions.h
    scene.h
    scene_edits.h
    scene_io.h
    scene_keys.h
    scene_validation.h
    starter_scene.h
  PUBLIC_LIBS squashpose::cage Eigen3::Eigen
  PRIVATE_LIBS nlohmann_json::nlohmann_json)
