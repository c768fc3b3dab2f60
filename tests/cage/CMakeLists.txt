# Tests of squashpose::cage. OpenMesh writes the OFF and PLY files the readers
# are checked on, an independent route to the same meshes; nlohmann-json builds
# the glTF files apart from the reader.
squashpose_add_folder_tests(cage squashpose::cage OpenMeshCore nlohmann_json::nlohmann_json)
