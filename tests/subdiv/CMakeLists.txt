# Tests of squashpose::subdiv. Each may use OpenSubdiv directly for independent
# cross-checks (Bfr, PrimvarRefiner) against the library's own code path.
squashpose_add_folder_tests(subdiv squashpose::subdiv OpenSubdiv::osdCPU)
