# cmake -P script: install the build into WORK_DIR/prefix, configure the
# tutorials against it with find_package(squashpose), build, run one, and check
# the OBJ it writes has the refined ball's vertex count; then the installed
# command writes a golden and the regression-test tutorial passes against it.
file(REMOVE_RECURSE ${WORK_DIR})
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGN}\n${out}\n${err}")
  endif()
  set(last_output "${out}" PARENT_SCOPE)
endfunction()

run(${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${WORK_DIR}/prefix)
foreach(f include/squashpose/deformer/rig.h include/squashpose/subdiv/refiner.h
          include/squashpose/regression/check.h
          lib/cmake/squashpose/squashposeConfig.cmake
          lib/cmake/squashpose/FindOpenSubdiv.cmake)
  if(NOT EXISTS ${WORK_DIR}/prefix/${f})
    message(FATAL_ERROR "not installed: ${f}")
  endif()
endforeach()
# Private headers stay private.
foreach(f deformer/layer.h subdiv/refiner_tables.h scene/json_reader.h)
  if(EXISTS ${WORK_DIR}/prefix/include/squashpose/${f})
    message(FATAL_ERROR "a private header was installed: ${f}")
  endif()
endforeach()

run(${CMAKE_COMMAND} -S ${SOURCE_DIR}/tutorials -B ${WORK_DIR}/build
    -DCMAKE_CXX_COMPILER=${CXX} -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH=${WORK_DIR}/prefix)
run(${CMAKE_COMMAND} --build ${WORK_DIR}/build -j2)
run(${WORK_DIR}/build/tutorial_4_write_obj ${SOURCE_DIR}/assets/ball/ball.json 12 ${WORK_DIR}/frame.obj)
file(STRINGS ${WORK_DIR}/frame.obj vertices REGEX "^v ")
list(LENGTH vertices count)
if(count LESS 100)
  message(FATAL_ERROR "the tutorial's OBJ has ${count} vertices")
endif()
message(STATUS "tutorial against the installed package wrote ${count} vertices")

run(${WORK_DIR}/prefix/bin/squashpose limit ${SOURCE_DIR}/assets/ball/ball.json --frames 1:24 --samples grid:3
    -o ${WORK_DIR}/golden.csv)
run(${WORK_DIR}/build/tutorial_5_regression_test ${SOURCE_DIR}/assets/ball/ball.json ${WORK_DIR}/golden.csv)
message(STATUS "the regression-test tutorial passes against the installed package")
