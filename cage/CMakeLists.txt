# squashpose::cage — cage topology, OBJ/OFF/PLY I/O with OpenSubdiv tags, glTF characters,
# validation, refinement and limit evaluation. OpenSubdiv stays inside the
# .cpp files; the public headers speak Eigen and plain structs.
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
    refiner.cpp
    refiner_build.cpp
    refiner_corners.cpp
    refiner_kernels.cpp
    refiner_memory.cpp
    refiner_topology.cpp
    # private headers
    gltf_accessor.h
    gltf_parts.h
    reader_tokens.h
    refiner_impl.h
    refiner_pool.h
    refiner_tables.h
    refiner_topology.h
  PUBLIC_HEADERS
    cage.h
    cage_io.h
    gltf.h
    refiner.h
    scheme_names.h
  PUBLIC_LIBS squashpose::base Eigen3::Eigen
  PRIVATE_LIBS OpenSubdiv::osdCPU Threads::Threads TinyGLTF::TinyGLTF)
# tiny_gltf.h includes stb_image*.h by bare name; Debian puts them under stb/.
find_path(SQUASHPOSE_STB_INCLUDE stb_image.h PATHS /usr/include/stb REQUIRED)
target_include_directories(squashpose_cage SYSTEM PRIVATE ${SQUASHPOSE_STB_INCLUDE})
