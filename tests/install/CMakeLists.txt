# The Debian package as a user installs it: cpack from this build's install
# rules, unpacked by dpkg-deb into a throw-away root; from there the command
# bakes, the tutorials build with find_package(squashpose) and pass, python3
# imports the module, and nothing names the build or the source tree. Then
# lintian on the same .deb.
find_program(SQUASHPOSE_BLENDER blender)
set(package_work ${CMAKE_CURRENT_BINARY_DIR}/debian_package)
add_test(NAME install.DebianPackage
  COMMAND ${CMAKE_COMMAND}
    -DCPACK=${CMAKE_CPACK_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
    -DWORK_DIR=${package_work} -DVERSION=${PROJECT_VERSION} -DCXX=${CMAKE_CXX_COMPILER}
    -DPYTHON=${SQUASHPOSE_PYTHON_EXECUTABLE} -DBLENDER=${SQUASHPOSE_BLENDER}
    -DVIEWER=$<TARGET_EXISTS:squashpose-viewer>
    -P ${CMAKE_CURRENT_SOURCE_DIR}/debian_package.cmake)
set_tests_properties(install.DebianPackage PROPERTIES TIMEOUT 900 LABELS install
  FIXTURES_SETUP debian_package)
find_program(SQUASHPOSE_LINTIAN lintian)
if(SQUASHPOSE_LINTIAN)
  # Errors fail; the warnings kept are listed in docs/packaging.md.
  add_test(NAME install.DebianPackageLintian
    COMMAND ${SQUASHPOSE_LINTIAN} --fail-on error --no-tag-display-limit ${package_work}/squashpose.deb)
  set_tests_properties(install.DebianPackageLintian PROPERTIES TIMEOUT 600 LABELS install
    FIXTURES_REQUIRED debian_package)
endif()

# One version everywhere: CMake's project(VERSION), with the git commit the
# build came from in the programs' --version.
set(check_version ${CMAKE_CURRENT_SOURCE_DIR}/check_version.cmake)
add_test(NAME version.Command COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:squashpose> -DNAME=squashpose
  -DVERSION=${PROJECT_VERSION} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${check_version})
if(TARGET squashpose-viewer)
  add_test(NAME version.Viewer COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:squashpose-viewer>
    -DNAME=squashpose-viewer -DVERSION=${PROJECT_VERSION} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${check_version})
endif()
add_test(NAME version.BuildCommitWithoutGit COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
  -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/build_commit -P ${CMAKE_CURRENT_SOURCE_DIR}/check_build_commit_without_git.cmake)
add_test(NAME version.AddonZip COMMAND ${CMAKE_COMMAND} -DZIP=${SQUASHPOSE_ADDON_ZIP} -DVERSION=${PROJECT_VERSION}
  -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/addon_version -P ${CMAKE_CURRENT_SOURCE_DIR}/check_addon_version.cmake)
add_test(NAME version.PythonModule COMMAND ${SQUASHPOSE_PYTHON_EXECUTABLE} -c
  "import squashpose; v = squashpose.__version__; assert v == '${PROJECT_VERSION}', v; print(v)")
set_tests_properties(version.PythonModule PROPERTIES LABELS python
  ENVIRONMENT "${SQUASHPOSE_PYTHON_TEST_ENVIRONMENT}")

# Each tutorial built in-tree, run on the bundled ball.
set(ball ${PROJECT_SOURCE_DIR}/assets/ball/ball.json)
add_test(NAME tutorials.LoadScene COMMAND tutorial_0_load_scene ${ball})
set_tests_properties(tutorials.LoadScene PROPERTIES PASS_REGULAR_EXPRESSION "layer squash-stretch: [1-9]")
add_test(NAME tutorials.Compile COMMAND tutorial_1_compile ${ball})
set_tests_properties(tutorials.Compile PROPERTIES PASS_REGULAR_EXPRESSION "sigma [0-9.e-]+ \\(suggested")
add_test(NAME tutorials.EvaluateFrame COMMAND tutorial_2_evaluate_frame ${ball} 12)
set_tests_properties(tutorials.EvaluateFrame PROPERTIES PASS_REGULAR_EXPRESSION "alpha\\[")
add_test(NAME tutorials.Refine COMMAND tutorial_3_refine ${ball} 12 0)
set_tests_properties(tutorials.Refine PROPERTIES PASS_REGULAR_EXPRESSION "surface points")
add_test(NAME tutorials.WriteObj
  COMMAND tutorial_4_write_obj ${ball} 12 ${CMAKE_CURRENT_BINARY_DIR}/tutorial_frame12.obj)
set_tests_properties(tutorials.WriteObj PROPERTIES PASS_REGULAR_EXPRESSION "wrote .*tutorial_frame12.obj")
add_test(NAME tutorials.BadSceneExits2 COMMAND tutorial_0_load_scene ${PROJECT_SOURCE_DIR}/assets/ball/ball.obj)
set_tests_properties(tutorials.BadSceneExits2 PROPERTIES WILL_FAIL ON)

# Tutorial 5 against a golden the command writes, and against a copy of it with
# one value of frame 12 changed, where it must fail naming that sample.
set(golden ${CMAKE_CURRENT_BINARY_DIR}/tutorial_ball_golden.csv)
add_test(NAME tutorials.RegressionGolden
  COMMAND squashpose limit ${ball} --frames 1:24 --samples grid:3 -o ${golden})
set_tests_properties(tutorials.RegressionGolden PROPERTIES FIXTURES_SETUP tutorial_golden)
add_test(NAME tutorials.RegressionTestPasses COMMAND tutorial_5_regression_test ${ball} ${golden})
set_tests_properties(tutorials.RegressionTestPasses PROPERTIES FIXTURES_REQUIRED tutorial_golden
  PASS_REGULAR_EXPRESSION "\\[  PASSED  \\] 1 test")
add_test(NAME tutorials.RegressionGoldenMoved
  COMMAND ${CMAKE_COMMAND} -DIN=${golden} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/tutorial_ball_moved.csv
    -P ${CMAKE_CURRENT_SOURCE_DIR}/move_golden_value.cmake)
set_tests_properties(tutorials.RegressionGoldenMoved PROPERTIES
  FIXTURES_REQUIRED tutorial_golden FIXTURES_SETUP tutorial_golden_moved)
add_test(NAME tutorials.RegressionTestFailsOnAMove
  COMMAND tutorial_5_regression_test ${ball} ${CMAKE_CURRENT_BINARY_DIR}/tutorial_ball_moved.csv)
set_tests_properties(tutorials.RegressionTestFailsOnAMove PROPERTIES FIXTURES_REQUIRED tutorial_golden_moved
  PASS_REGULAR_EXPRESSION "1 beyond tolerance.*beyond: frame 12 sample 0 ")
