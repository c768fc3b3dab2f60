# squashpose::base — what every other part needs: the InputError every bad
# input becomes, file I/O (atomic write, whole-file read), the memory limit,
# shortest round-trip number text, parallelFor, did-you-mean, the version, the
# PNG encoder. Standard library only, and stb_image_write (header-only, private).
find_path(SQUASHPOSE_STB_WRITE_INCLUDE stb_image_write.h PATHS /usr/include/stb REQUIRED)
configure_file(version.h.in ${PROJECT_BINARY_DIR}/generated/base/version.h @ONLY)
squashpose_add_library(base
  SOURCES
    atomic_file.cpp
    did_you_mean.cpp
    file_io.cpp
    memory_limit.cpp
    number_text.cpp
    png_file.cpp
    staging_folder.cpp
    stale_files.cpp
    text_quote.cpp
  PUBLIC_HEADERS
    atomic_file.h
    did_you_mean.h
    error.h
    file_io.h
    memory_limit.h
    name_table.h
    number_text.h
    parallel_for.h
    problem_list.h
    png_file.h
    staging_folder.h
    stale_files.h
    text_quote.h
    ${PROJECT_BINARY_DIR}/generated/base/version.h
  PUBLIC_LIBS Threads::Threads)
target_include_directories(squashpose_base PUBLIC $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/generated>)
target_include_directories(squashpose_base SYSTEM PRIVATE ${SQUASHPOSE_STB_WRITE_INCLUDE})
