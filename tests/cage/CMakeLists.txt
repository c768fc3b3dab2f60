# Tests of squashpose::cage. Each may use OpenSubdiv directly for independent
# cross-checks (Bfr, PrimvarRefiner) against the library's own code path.
squashpose_add_folder_tests(cage squashpose::cage OpenSubdiv::osdCPU OpenMeshCore)
