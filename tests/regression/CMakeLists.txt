# Tests of squashpose::regression: sample sets, the limit tables and their text,
# the comparison and its reports.
squashpose_add_folder_tests(regression squashpose::regression)
