# Tests of squashpose::bake: the bake plan and each writer (GLB, OBJ, CSV, PNG).
squashpose_add_folder_tests(bake squashpose::bake)
