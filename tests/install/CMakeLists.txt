# The installable package, as another project uses it: `cmake --install` into
# a fresh prefix, then the tutorials configured as a project of their own with
# find_package(squashpose), built and run on the bundled ball. And each
# tutorial built in-tree, run on the same scene.
add_test(NAME install.TutorialsBuildAgainstInstalledPackage
  COMMAND ${CMAKE_COMMAND}
    -DBUILD_DIR=${PROJECT_BINARY_DIR}
    -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/installed
    -DCXX=${CMAKE_CXX_COMPILER}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/tutorials_against_install.cmake)
set_tests_properties(install.TutorialsBuildAgainstInstalledPackage PROPERTIES TIMEOUT 900 LABELS install)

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
