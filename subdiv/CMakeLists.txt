# squashpose::subdiv — the subdivision engine: a cage refined uniformly to a
# level, or evaluated on its limit surface, precomputed once and evaluated per
# frame without allocating. OpenSubdiv stays inside the .cpp files; the public
# header speaks Eigen and plain structs.
squashpose_add_library(subdiv
  SOURCES
    refiner.cpp
    refiner_basis.cpp
    refiner_build.cpp
    refiner_corners.cpp
    refiner_grids.cpp
    refiner_grids_avx2.cpp
    refiner_grids_avx512.cpp
    refiner_kernels.cpp
    refiner_memory.cpp
    refiner_simd.cpp
    refiner_store_pieces.cpp
    refiner_topology.cpp
    # private headers
    refiner_avx2_rows.h
    refiner_impl.h
    refiner_tables.h
    refiner_topology.h
  PUBLIC_HEADERS
    refiner.h
  PUBLIC_LIBS squashpose::cage Eigen3::Eigen
  PRIVATE_LIBS OpenSubdiv::osdCPU Threads::Threads)
# sqrt without errno, so that the grid kernels' square roots vectorise (the
# results are the same: IEEE square roots either way); no contraction into
# fused multiply-adds, which AVX-512 has and the baseline has not, so that
# every build of the kernels gives the same bytes.
set_source_files_properties(refiner_grids.cpp refiner_grids_avx2.cpp refiner_grids_avx512.cpp PROPERTIES COMPILE_OPTIONS "-fno-math-errno;-ffp-contract=off")
