# squashpose::deformer — animation, pose features, RBF, lattice, layers,
# Scene -> Rig compile and evaluate, scene JSON and exporters.
# Every .cpp in this folder belongs to the library (the glob picks up new files).
find_package(nlohmann_json REQUIRED)

# tinygltf: Debian ships a CMake package; fall back to the bare library and header.
find_package(TinyGLTF QUIET CONFIG)
if(TARGET TinyGLTF::TinyGLTF)
  set(SQUASHPOSE_TINYGLTF TinyGLTF::TinyGLTF)
else()
  find_library(SQUASHPOSE_TINYGLTF_LIB NAMES tinygltf REQUIRED)
  find_path(SQUASHPOSE_TINYGLTF_INCLUDE tiny_gltf.h REQUIRED)
  add_library(squashpose_tinygltf INTERFACE)
  target_link_libraries(squashpose_tinygltf INTERFACE ${SQUASHPOSE_TINYGLTF_LIB})
  target_include_directories(squashpose_tinygltf SYSTEM INTERFACE ${SQUASHPOSE_TINYGLTF_INCLUDE})
  set(SQUASHPOSE_TINYGLTF squashpose_tinygltf)
endif()
# tiny_gltf.h includes stb_image*.h by bare name; Debian puts them under stb/.
find_path(SQUASHPOSE_STB_INCLUDE stb_image.h PATHS /usr/include/stb REQUIRED)

file(GLOB DEFORMER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(squashpose_deformer STATIC ${DEFORMER_SOURCES})
add_library(squashpose::deformer ALIAS squashpose_deformer)
target_include_directories(squashpose_deformer PUBLIC ${PROJECT_SOURCE_DIR})
target_include_directories(squashpose_deformer SYSTEM PRIVATE ${SQUASHPOSE_STB_INCLUDE})
target_link_libraries(squashpose_deformer
  PUBLIC Eigen3::Eigen squashpose::cage
  PRIVATE nlohmann_json::nlohmann_json ${SQUASHPOSE_TINYGLTF})
squashpose_target_options(squashpose_deformer)
