# squashpose::cage — the cage's data (topology, rest positions, OpenSubdiv's
# tags), OBJ/OFF/PLY readers and writers, validation. Its refinement is
# squashpose::subdiv's.
squashpose_add_library(cage
  SOURCES
    cage_io.cpp
    cage_validation.cpp
    obj_reader.cpp
    obj_writer.cpp
    off_reader.cpp
    ply_reader.cpp
    reader_tokens.cpp
    # private headers
    reader_tokens.h
  PUBLIC_HEADERS
    cage.h
    cage_io.h
    scheme_names.h
  PUBLIC_LIBS squashpose::base Eigen3::Eigen)
