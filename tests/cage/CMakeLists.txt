# Tests of squashpose::cage. Each may use OpenSubdiv directly for independent
# cross-checks (Bfr, PrimvarRefiner) against the library's own code path.
# (nlohmann-json: the glTF tests build their files apart from the reader.)
squashpose_add_folder_tests(cage squashpose::cage OpenSubdiv::osdCPU OpenMeshCore nlohmann_json::nlohmann_json)
