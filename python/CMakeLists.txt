# The Python module `squashpose` over the libraries (pybind11). It is built
# against Debian's Python 3 (python3-dev), which is the Python Debian's Blender
# runs, so the same .so imports in plain python3 scripts and inside Blender.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  # A user's PATH may put another python3 first (pyenv, conda); the module
  # must match the interpreter Blender embeds.
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(Python3 COMPONENTS Interpreter Development.Module REQUIRED)
find_package(pybind11 CONFIG REQUIRED)

pybind11_add_module(squashpose_python
  module.cpp
  bind_arrays.h
  bind_enums.h
  bind_cage.cpp
  bind_scene.cpp
  bind_rig.cpp
  bind_regression.cpp
  bindings.h)
set_target_properties(squashpose_python PROPERTIES OUTPUT_NAME squashpose)
target_link_libraries(squashpose_python PRIVATE squashpose::bake squashpose::regression squashpose::deformer squashpose::scene squashpose::subdiv squashpose::cage
                                                squashpose::base)
squashpose_target_options(squashpose_python)
# The folder holding the module, for tests and the add-on package.
set(SQUASHPOSE_PYTHON_MODULE_DIR ${CMAKE_CURRENT_BINARY_DIR} CACHE INTERNAL "")
set(SQUASHPOSE_PYTHON_EXECUTABLE ${Python3_EXECUTABLE} CACHE INTERNAL "")
