# squashpose::cage — cage topology, OBJ/OFF/PLY I/O with OpenSubdiv tags,
# validation, refinement and limit evaluation. OpenSubdiv stays inside the
# .cpp files; the public headers speak Eigen and plain structs.
squashpose_add_library(cage
  SOURCES
    cage_io.cpp
    cage_validation.cpp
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
    reader_tokens.h
    refiner_impl.h
    refiner_pool.h
    refiner_tables.h
    refiner_topology.h
  PUBLIC_HEADERS
    cage.h
    cage_io.h
    refiner.h
    scheme_names.h
  PUBLIC_LIBS squashpose::base Eigen3::Eigen
  PRIVATE_LIBS OpenSubdiv::osdCPU Threads::Threads)
