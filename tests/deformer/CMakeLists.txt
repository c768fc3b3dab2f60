# Tests of squashpose::deformer: animation, pose features, RBF, lattice, the Rig.
# (nlohmann-json: the glTF tests build their files apart from the reader.)
squashpose_add_folder_tests(deformer squashpose::deformer nlohmann_json::nlohmann_json)
