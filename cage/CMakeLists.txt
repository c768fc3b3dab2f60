# squashpose::cage — the cage's data (topology, rest positions, OpenSubdiv's
# tags), OBJ/OFF/PLY and glTF readers, writers, validation. Its refinement is
# squashpose::subdiv's.
squashpose_add_library(cage
  SOURCES
    cage_io.cpp
    cage_validation.cpp
    gltf_accessor.cpp
    gltf_mesh.cpp
    gltf_reader.cpp
    gltf_scene.cpp
    obj_reader.cpp
    obj_writer.cpp
    off_reader.cpp
    ply_reader.cpp
    reader_tokens.cpp
    # private headers
    gltf_accessor.h
    gltf_parts.h
    reader_tokens.h
  PUBLIC_HEADERS
    cage.h
    cage_io.h
    gltf.h
    scheme_names.h
  PUBLIC_LIBS squashpose::base Eigen3::Eigen
  PRIVATE_LIBS TinyGLTF::TinyGLTF)
# tiny_gltf.h includes stb_image*.h by bare name; Debian puts them under stb/.
find_path(SQUASHPOSE_STB_INCLUDE stb_image.h PATHS /usr/include/stb REQUIRED)
target_include_directories(squashpose_cage SYSTEM PRIVATE ${SQUASHPOSE_STB_INCLUDE})
