# Tests of squashpose::deformer: animation, pose features, RBF, lattice, the Rig.
squashpose_add_folder_tests(deformer squashpose::deformer)
