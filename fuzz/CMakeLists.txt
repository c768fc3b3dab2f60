# libFuzzer targets (SQUASHPOSE_FUZZ=ON, clang). Each reads one kind of file a
# user may be handed; whatever the bytes, it must return a value or throw
# InputError with one line — a crash, hang, leak, sanitizer report or any other
# exception is a finding. `make fuzz` runs each for a set time (scripts/fuzz);
# CI runs each briefly over its corpus. fuzz/corpus/<target>/ holds every input
# that ever failed; the seeds come from assets/ and the tests' data.
function(squashpose_add_fuzzer name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE SQUASHPOSE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  squashpose_target_options(${name})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endfunction()

squashpose_add_fuzzer(fuzz_cage SOURCES fuzz_cage.cpp LIBS squashpose::cage)
squashpose_add_fuzzer(fuzz_scene SOURCES fuzz_scene.cpp LIBS squashpose::scene)
squashpose_add_fuzzer(fuzz_obj_frame SOURCES fuzz_obj_frame.cpp LIBS squashpose::scene)
squashpose_add_fuzzer(fuzz_samples_csv SOURCES fuzz_samples_csv.cpp LIBS squashpose::regression)
squashpose_add_fuzzer(fuzz_limit_table SOURCES fuzz_limit_table.cpp LIBS squashpose::regression)
squashpose_add_fuzzer(fuzz_sample_spec SOURCES fuzz_sample_spec.cpp LIBS squashpose::regression)
squashpose_add_fuzzer(fuzz_gltf SOURCES fuzz_gltf.cpp LIBS squashpose::cage)
