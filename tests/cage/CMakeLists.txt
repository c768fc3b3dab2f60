# Tests of squashpose::cage. OpenMesh writes the OFF and PLY files the readers
# are checked on, an independent route to the same meshes.
squashpose_add_folder_tests(cage squashpose::cage OpenMeshCore)
