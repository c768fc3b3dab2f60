# Tests of squashpose::base: number text, parallelFor, file I/O, did-you-mean.
squashpose_add_folder_tests(base squashpose::base)
