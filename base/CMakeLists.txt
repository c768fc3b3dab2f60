# squashpose::base — what every other part needs: the InputError every bad
# input becomes, file I/O (atomic write, whole-file read), the memory limit,
# shortest round-trip number text, the thread pool and parallelFor,
# did-you-mean, the version, the PNG encoder. Standard library only, and stb_image_write (header-only, private).
find_path(SQUASHPOSE_STB_WRITE_INCLUDE stb_image_write.h PATHS /usr/include/stb REQUIRED)
configure_file(version.h.in ${PROJECT_BINARY_DIR}/generated/base/version.h @ONLY)
# The commit is looked up at every build, not only at configure time, so a
# rebuild after a commit names the new one; the file changes only with it.
set(version_commit_cpp ${PROJECT_BINARY_DIR}/generated/base/version_commit.cpp)
add_custom_target(squashpose_build_commit
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DIN=${CMAKE_CURRENT_SOURCE_DIR}/version_commit.cpp.in -DOUT=${version_commit_cpp}
          -P ${PROJECT_SOURCE_DIR}/cmake/BuildCommit.cmake
  BYPRODUCTS ${version_commit_cpp}
  COMMENT "" VERBATIM)
squashpose_add_library(base
  SOURCES
    atomic_file.cpp
    did_you_mean.cpp
    file_io.cpp
    memory_limit.cpp
    number_text.cpp
    parallel.cpp
    png_file.cpp
    staging_folder.cpp
    stale_files.cpp
    text_quote.cpp
    ${version_commit_cpp}
  PUBLIC_HEADERS
    atomic_file.h
    did_you_mean.h
    error.h
    file_io.h
    memory_limit.h
    name_table.h
    number_text.h
    parallel.h
    problem_list.h
    png_file.h
    staging_folder.h
    stale_files.h
    text_quote.h
    ${PROJECT_BINARY_DIR}/generated/base/version.h
  PUBLIC_LIBS Threads::Threads)
target_include_directories(squashpose_base PUBLIC $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/generated>)
add_dependencies(squashpose_base squashpose_build_commit)
target_include_directories(squashpose_base SYSTEM PRIVATE ${SQUASHPOSE_STB_WRITE_INCLUDE})
