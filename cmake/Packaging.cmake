# The Debian binary package, built by CPack's DEB generator from the install
# rules (`make package`, or `cpack -G DEB` in a build folder). Beyond the
# libraries, headers and squashposeConfig.cmake (top-level CMakeLists) and the
# two programs (cli/, viewer/), it installs:
#   /usr/lib/python3/dist-packages   the Python module, where Debian's python3
#                                    and Debian's Blender look
#   /usr/share/squashpose            the Blender add-on zip and the examples
#   /usr/share/man/man1              man pages made from the --help texts
#   /usr/share/bash-completion       completion of subcommands and their flags
#   /usr/share/doc/squashpose        copyright, changelog
# Every destination is relative, so `cmake --install --prefix P` lays out the
# same tree under P.
set(SQUASHPOSE_SHARE_DIR ${CMAKE_INSTALL_DATADIR}/squashpose)
set(SQUASHPOSE_DOC_DIR ${CMAKE_INSTALL_DATADIR}/doc/squashpose)
set(packaging_dir ${PROJECT_SOURCE_DIR}/packaging)
set(packaging_out ${PROJECT_BINARY_DIR}/packaging)

if(TARGET squashpose_python)
  # Debian's own modules live in lib/python3/dist-packages (not the
  # multiarch lib folder): one folder every python3.x and Blender searches.
  install(TARGETS squashpose_python LIBRARY DESTINATION lib/python3/dist-packages)
  install(FILES ${SQUASHPOSE_ADDON_ZIP} DESTINATION ${SQUASHPOSE_SHARE_DIR})
endif()
install(DIRECTORY ${PROJECT_SOURCE_DIR}/assets/ DESTINATION ${SQUASHPOSE_SHARE_DIR}/examples)

# Man pages from the programs' own --help, so they never drift from them.
find_program(SQUASHPOSE_HELP2MAN help2man)
find_program(SQUASHPOSE_GZIP gzip)
set(man_pages)
function(squashpose_man_page program summary)
  set(page ${packaging_out}/${program}.1.gz)
  add_custom_command(OUTPUT ${page}
    COMMAND ${CMAKE_COMMAND} -DHELP2MAN=${SQUASHPOSE_HELP2MAN} -DGZIP=${SQUASHPOSE_GZIP}
            -DPROGRAM=$<TARGET_FILE:${program}> -DNAME=${program} -DSUMMARY=${summary}
            -DVERSION=${PROJECT_VERSION} -DOUT=${page}
            -P ${packaging_dir}/man_page.cmake
    DEPENDS ${program} ${packaging_dir}/man_page.cmake
    COMMENT "man page: ${program}.1" VERBATIM)
  set(man_pages ${man_pages} ${page} PARENT_SCOPE)
endfunction()
if(SQUASHPOSE_HELP2MAN AND SQUASHPOSE_GZIP)
  squashpose_man_page(squashpose "pose-space squash and stretch for subdivision surfaces")
  if(TARGET squashpose-viewer)
    squashpose_man_page(squashpose-viewer "the squashpose authoring viewer")
  endif()
  add_custom_target(man_pages ALL DEPENDS ${man_pages})
  install(FILES ${man_pages} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
else()
  message(STATUS "help2man not found: no man pages (scripts/bootstrap installs it)")
endif()

# Bash completion: one script for both commands, which asks the program for
# its subcommands and flags, so it knows every flag the build has.
set(completion_dir ${CMAKE_INSTALL_DATADIR}/bash-completion/completions)
install(FILES ${packaging_dir}/squashpose.bash-completion DESTINATION ${completion_dir} RENAME squashpose)
if(TARGET squashpose-viewer)
  install(FILES ${packaging_dir}/squashpose.bash-completion DESTINATION ${completion_dir}
          RENAME squashpose-viewer)
endif()

# Debian's documentation files: copyright (from LICENSE's licence), the
# changelog in Debian's format, the project's CHANGELOG.md, both compressed
# without a time stamp so the package is reproducible.
execute_process(COMMAND git -C ${PROJECT_SOURCE_DIR} log -1 --format=%cD
                OUTPUT_VARIABLE changelog_date OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT changelog_date)
  string(TIMESTAMP changelog_date "%a, %d %b %Y %H:%M:%S +0000" UTC)
endif()
set(SQUASHPOSE_MAINTAINER "squashpose developers <squashpose@users.noreply.github.com>")
configure_file(${packaging_dir}/changelog.Debian.in ${packaging_out}/changelog @ONLY)
set(doc_files ${packaging_out}/changelog.gz ${packaging_out}/CHANGELOG.md.gz)
add_custom_command(OUTPUT ${doc_files}
  COMMAND ${SQUASHPOSE_GZIP} -9nc ${packaging_out}/changelog > ${packaging_out}/changelog.gz
  COMMAND ${SQUASHPOSE_GZIP} -9nc ${PROJECT_SOURCE_DIR}/CHANGELOG.md > ${packaging_out}/CHANGELOG.md.gz
  DEPENDS ${packaging_out}/changelog ${PROJECT_SOURCE_DIR}/CHANGELOG.md)
add_custom_target(package_docs ALL DEPENDS ${doc_files})
install(FILES ${packaging_dir}/copyright ${doc_files} DESTINATION ${SQUASHPOSE_DOC_DIR})

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME squashpose)
set(CPACK_PACKAGE_VENDOR squashpose)
set(CPACK_PACKAGE_CONTACT "${SQUASHPOSE_MAINTAINER}")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "pose-space squash and stretch for subdivision surfaces")
# Debian's extended description: lines under 80 columns, as lintian wants.
string(JOIN "\n" CPACK_PACKAGE_DESCRIPTION
  "Sculpted pose instances of a subdivision cage are tied to the pose of an"
  "animation at their frame and blended per frame by a Gaussian RBF in that"
  "pose space (Roberts & Mallett, A Pose Space for Squash and Stretch"
  "Deformation); OpenSubdiv refines the cage."
  "."
  "The package holds the squashpose command (bake to glTF, OBJ, CSV and PNG;"
  "refine; inspect), the squashpose-viewer authoring viewer, the C++ libraries"
  "with their CMake package, the Python module and the Blender add-on.")
set(CPACK_RESOURCE_FILE_LICENSE ${PROJECT_SOURCE_DIR}/LICENSE)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_INSTALL_DEFAULT_DIRECTORY_PERMISSIONS
    OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION graphics)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION ON)
# The shared libraries the programs and the module link, from dpkg-shlibdeps.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(depends)
if(TARGET squashpose_python)
  # The module is built for one Python (its ABI tag is in its file name).
  execute_process(COMMAND ${SQUASHPOSE_PYTHON_EXECUTABLE} -c
                          "import sys; print(sys.version_info[0], sys.version_info[1], sys.version_info[1] + 1)"
                  OUTPUT_VARIABLE python_version OUTPUT_STRIP_TRAILING_WHITESPACE COMMAND_ERROR_IS_FATAL ANY)
  separate_arguments(python_version)
  list(GET python_version 0 major)
  list(GET python_version 1 minor)
  list(GET python_version 2 next_minor)
  list(APPEND depends "python3 (>= ${major}.${minor})" "python3 (<< ${major}.${next_minor})")
endif()
list(JOIN depends ", " CPACK_DEBIAN_PACKAGE_DEPENDS)
# What find_package(squashpose) looks for (cmake/squashposeConfig.cmake.in).
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "cmake, libosd-dev, libeigen3-dev, nlohmann-json3-dev, libtinygltf-dev")
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "blender")
include(CPack)
