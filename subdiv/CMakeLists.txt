# squashpose::subdiv — the subdivision engine: a cage refined uniformly to a
# level, or evaluated on its limit surface, precomputed once and evaluated per
# frame without allocating. OpenSubdiv stays inside the .cpp files; the public
# header speaks Eigen and plain structs.
squashpose_add_library(subdiv
  SOURCES
    refiner.cpp
    refiner_build.cpp
    refiner_corners.cpp
    refiner_kernels.cpp
    refiner_memory.cpp
    refiner_topology.cpp
    # private headers
    refiner_impl.h
    refiner_tables.h
    refiner_topology.h
  PUBLIC_HEADERS
    refiner.h
  PUBLIC_LIBS squashpose::cage Eigen3::Eigen
  PRIVATE_LIBS OpenSubdiv::osdCPU Threads::Threads)
