# One executable per test_*.cpp, each linking the deformer library.
file(GLOB DEFORMER_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(src ${DEFORMER_TESTS})
  get_filename_component(name ${src} NAME_WE)
  squashpose_add_test(deformer_${name} SOURCES ${src} LIBS squashpose::deformer)
  target_include_directories(deformer_${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
endforeach()
