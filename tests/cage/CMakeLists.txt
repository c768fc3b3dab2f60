# One executable per test_*.cpp; each may use OpenSubdiv directly for
# independent cross-checks (Bfr) against the library's own code path.
file(GLOB CAGE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(src ${CAGE_TESTS})
  get_filename_component(name ${src} NAME_WE)
  squashpose_add_test(cage_${name} SOURCES ${src}
    LIBS squashpose::cage OpenSubdiv::osdCPU OpenMeshCore)
  target_include_directories(cage_${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
endforeach()
