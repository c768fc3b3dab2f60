# Tests of squashpose::regression: sample sets, the limit tables and their text,
# the comparison and its reports.
squashpose_add_folder_tests(regression squashpose::regression)
# The sample-set test checks samples against Bfr's parametrisation directly,
# the report test parses the JSON.
target_link_libraries(regression_test_sample_sets PRIVATE OpenSubdiv::osdCPU)
target_link_libraries(regression_test_compare PRIVATE nlohmann_json::nlohmann_json)
