# The `squashpose` command: a thin shell over the libraries. It parses the
# arguments, names its flags in messages, calls the libraries and prints.
add_executable(squashpose
  args.cpp
  cage_options.cpp
  cmd_bake.cpp
  cmd_clean.cpp
  cmd_init.cpp
  cmd_inspect.cpp
  cmd_limit.cpp
  cmd_refine.cpp
  command.cpp
  main.cpp
  args.h
  cage_options.h
  command.h
  flag_errors.h)
target_link_libraries(squashpose PRIVATE squashpose::bake squashpose::regression)
squashpose_target_options(squashpose)
install(TARGETS squashpose RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
