# Benchmarks of the reference workload (docs/design.md §6), kept out of the test
# suite. Run them with `make bench` (scripts/bench). One executable per
# bench_*.cpp, named squashpose_bench_<name>; all share the reference cage.
find_package(benchmark REQUIRED)

add_library(squashpose_bench_support STATIC reference_cage.cpp)
target_include_directories(squashpose_bench_support PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(squashpose_bench_support PUBLIC squashpose::cage)
squashpose_target_options(squashpose_bench_support)

file(GLOB BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(src ${BENCH_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  string(REGEX REPLACE "^bench_" "" short ${name})
  set(target squashpose_bench_${short})
  add_executable(${target} ${src})
  target_link_libraries(${target} PRIVATE squashpose_bench_support squashpose::subdiv squashpose::cage
                        OpenSubdiv::osdCPU benchmark::benchmark Threads::Threads)
  target_link_libraries(${target} PRIVATE squashpose::bake)
  # The bundled examples (assets/) are read from the source tree.
  target_compile_definitions(${target} PRIVATE SQUASHPOSE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  squashpose_target_options(${target})
endforeach()

# The viewer's benchmark needs its GL renderer (and so GLFW).
if(SQUASHPOSE_BUILD_VIEWER)
  target_link_libraries(squashpose_bench_viewer PRIVATE squashpose::viewer_gl)
else()
  set_target_properties(squashpose_bench_viewer PROPERTIES EXCLUDE_FROM_ALL ON)
endif()
