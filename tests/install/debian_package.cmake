# cmake -P script: the Debian package as a user gets it. CPack builds the .deb
# from BUILD_DIR's install rules, dpkg-deb unpacks it into a throw-away root,
# and from that root alone: the command prints its version and bakes the
# bundled ball, the tutorials build with find_package(squashpose) and pass,
# python3 imports the module, the completion offers subcommands and flags;
# nothing installed names the build or the source tree.
file(REMOVE_RECURSE ${WORK_DIR})
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGN}\n${out}\n${err}")
  endif()
  set(last_output "${out}" PARENT_SCOPE)
endfunction()
function(expect_match text pattern what)
  if(NOT text MATCHES "${pattern}")
    message(FATAL_ERROR "${what}: expected to match '${pattern}', got:\n${text}")
  endif()
endfunction()

run(${CPACK} -G DEB --config ${BUILD_DIR}/CPackConfig.cmake -B ${WORK_DIR}/package)
file(GLOB deb ${WORK_DIR}/package/squashpose_${VERSION}_*.deb)
if(NOT deb)
  message(FATAL_ERROR "cpack wrote no squashpose_${VERSION}_*.deb into ${WORK_DIR}/package")
endif()
file(SIZE ${deb} size)
message(STATUS "package: ${deb} (${size} bytes)")
file(COPY_FILE ${deb} ${WORK_DIR}/squashpose.deb)  # for the lintian test

# The dependencies dpkg-shlibdeps computed: OpenSubdiv's and the C++ runtime's
# libraries, and the one Python the module is built for.
run(dpkg-deb --field ${deb} Depends)
expect_match("${last_output}" "libosdcpu3" "Depends")
expect_match("${last_output}" "libstdc\\+\\+6" "Depends")
if(VIEWER)
  expect_match("${last_output}" "libglfw3" "Depends")
endif()
expect_match("${last_output}" "python3 \\(>= 3\\.[0-9]+\\), python3 \\(<< 3\\.[0-9]+\\)" "Depends")

set(root ${WORK_DIR}/root)
run(dpkg-deb -x ${deb} ${root})
set(usr ${root}/usr)
set(installed bin/squashpose include/squashpose/deformer/rig.h include/squashpose/subdiv/refiner.h include/squashpose/base/version.h
    include/squashpose/regression/check.h lib/cmake/squashpose/squashposeConfig.cmake
    lib/cmake/squashpose/FindOpenSubdiv.cmake share/squashpose/squashpose_blender.zip
    share/squashpose/examples/ball/ball.json share/man/man1/squashpose.1.gz
    share/bash-completion/completions/squashpose share/doc/squashpose/copyright
    share/doc/squashpose/changelog.gz)
if(VIEWER)
  list(APPEND installed bin/squashpose-viewer share/man/man1/squashpose-viewer.1.gz
                        share/bash-completion/completions/squashpose-viewer)
endif()
foreach(f ${installed})
  if(NOT EXISTS ${usr}/${f})
    message(FATAL_ERROR "not in the package: /usr/${f}")
  endif()
endforeach()
# Private headers stay private.
foreach(f deformer/layer.h subdiv/refiner_tables.h scene/json_reader.h)
  if(EXISTS ${usr}/include/squashpose/${f})
    message(FATAL_ERROR "a private header is in the package: ${f}")
  endif()
endforeach()

# Nothing points back into the build or the source: no RPATH or RUNPATH in any
# program or module, no path of either in any installed text file.
file(GLOB elves ${usr}/bin/* ${usr}/lib/python3/dist-packages/*.so)
foreach(elf ${elves})
  run(readelf -d ${elf})
  if(last_output MATCHES "\\((RPATH|RUNPATH)\\)[^\n]*")
    message(FATAL_ERROR "${elf} has ${CMAKE_MATCH_0}")
  endif()
endforeach()
file(GLOB_RECURSE texts ${usr}/include/* ${usr}/lib/cmake/* ${usr}/share/bash-completion/*
                        ${usr}/share/squashpose/examples/*.json)
foreach(f ${texts})
  file(READ ${f} text)
  foreach(tree ${BUILD_DIR} ${SOURCE_DIR})
    string(FIND "${text}" "${tree}" at)
    if(NOT at EQUAL -1)
      message(FATAL_ERROR "${f} names ${tree}")
    endif()
  endforeach()
endforeach()
list(LENGTH texts text_count)
message(STATUS "no build or source path in ${text_count} installed text files, no RPATH in ${elves}")

# The command, from the root.
run(${usr}/bin/squashpose --version)
expect_match("${last_output}" "^squashpose ${VERSION}( \\(commit [0-9a-f]+(-dirty)?\\))?\n$" "--version")
run(${usr}/bin/squashpose bake ${usr}/share/squashpose/examples/ball/ball.json -o ${WORK_DIR}/ball)
foreach(f ball.glb ball.png)
  if(NOT EXISTS ${WORK_DIR}/ball/${f})
    file(GLOB written ${WORK_DIR}/ball/*)
    message(FATAL_ERROR "the bake from the package wrote no ${f}; it wrote: ${written}")
  endif()
endforeach()

# The man page holds every subcommand's help.
run(gzip -dc ${usr}/share/man/man1/squashpose.1.gz)
expect_match("${last_output}" "\\.SS bake" "squashpose.1")
expect_match("${last_output}" "\\.SS refine\n.*--level" "squashpose.1")

# Bash completion: subcommands, a subcommand's flag, the viewer's flag.
run(bash ${CMAKE_CURRENT_LIST_DIR}/check_completion.sh ${root})
set(expected "^[^\n]*bake[^\n]* inspect [^\n]*refine[^\n]*\n--level\nbake\n")
if(VIEWER)
  string(APPEND expected "--screenshot\n")
endif()
expect_match("${last_output}" "${expected}$" "completion")

# The tutorials against the package: find_package(squashpose) from the root.
set(cmake_dir ${usr}/lib/cmake/squashpose)
run(${CMAKE_COMMAND} -S ${SOURCE_DIR}/tutorials -B ${WORK_DIR}/tutorials -DCMAKE_CXX_COMPILER=${CXX}
    -DCMAKE_BUILD_TYPE=Release -Dsquashpose_DIR=${cmake_dir})
file(STRINGS ${WORK_DIR}/tutorials/CMakeCache.txt found REGEX "^squashpose_DIR:")
expect_match("${found}" "=${cmake_dir}$" "the tutorials' squashpose_DIR")
run(${CMAKE_COMMAND} --build ${WORK_DIR}/tutorials -j2)
set(ball ${usr}/share/squashpose/examples/ball/ball.json)
run(${WORK_DIR}/tutorials/tutorial_4_write_obj ${ball} 12 ${WORK_DIR}/frame.obj)
file(STRINGS ${WORK_DIR}/frame.obj vertices REGEX "^v ")
list(LENGTH vertices count)
if(count LESS 100)
  message(FATAL_ERROR "the tutorial's OBJ has ${count} vertices")
endif()
run(${usr}/bin/squashpose limit ${ball} --frames 1:24 --samples grid:3 -o ${WORK_DIR}/golden.csv)
run(${WORK_DIR}/tutorials/tutorial_5_regression_test ${ball} ${WORK_DIR}/golden.csv)
message(STATUS "the tutorials built against the package pass (${count} vertices at frame 12)")

# The module, from the root's dist-packages only.
set(ENV{PYTHONPATH} ${usr}/lib/python3/dist-packages)
# (newlines, not semicolons, between statements: run() gets its command as a list)
run(${PYTHON} -c "import squashpose\nprint(squashpose.__file__)\nprint(squashpose.__version__)")
expect_match("${last_output}" "^${usr}/lib/python3/dist-packages/squashpose[^\n]*\\.so\n${VERSION}\n$" "import squashpose")
# Debian's Blender searches the folder the package installs the module into.
if(BLENDER)
  run(${BLENDER} -b --factory-startup --python-exit-code 1 --python-expr
      "import sys\nassert '/usr/lib/python3/dist-packages' in sys.path, sys.path")
endif()
message(STATUS "python3 imports the package's module")
