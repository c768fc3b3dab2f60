# Tests of squashpose::scene: reading and writing scene files, the broken-scene
# corpus (broken_scenes/), the documented keys.
squashpose_add_folder_tests(scene squashpose::scene)
