# squashpose::regression — regression checks of limit-surface positions: sample
# sets (a face,u,v file, the level-L vertices, a grid per face, random points),
# the limit surface of a cage or of a scene's deformed shot at them, the CSV
# form of the values, and their comparison against goldens.
squashpose_add_library(regression
  SOURCES
    check.cpp
    compare.cpp
    comparison_json.cpp
    comparison_summary.cpp
    limit_table.cpp
    sample_file.cpp
    sample_sets.cpp
  PUBLIC_HEADERS
    check.h
    compare.h
    comparison_json.h
    comparison_summary.h
    limit_table.h
    sample_file.h
    sample_sets.h
  PUBLIC_LIBS squashpose::deformer
  PRIVATE_LIBS OpenSubdiv::osdCPU nlohmann_json::nlohmann_json Threads::Threads)
