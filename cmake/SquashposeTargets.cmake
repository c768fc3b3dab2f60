# Helpers every folder's CMakeLists uses, so that each library is declared the
# same way: one static library per folder, its sources and public headers named
# explicitly, installed and exported as squashpose::<folder>.

# The project's compile options. Warnings are always on; -Werror only with
# SQUASHPOSE_WERROR (on in CI), so a newer compiler's new warning never stops a
# user's build.
function(squashpose_target_options target)
  target_compile_options(${target} PRIVATE -Wall -Wextra)
  if(SQUASHPOSE_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
  if(SQUASHPOSE_SANITIZE OR SQUASHPOSE_FUZZ)
    target_compile_options(${target} PRIVATE -fsanitize=address,undefined -fno-sanitize-recover=all
                                             -fno-omit-frame-pointer)
    # PUBLIC within the build: a static library's instrumented objects need the
    # sanitizer runtimes in whatever program links them, the tutorials included.
    # The installed package stays uninstrumented to its users.
    target_link_options(${target} PUBLIC $<BUILD_INTERFACE:-fsanitize=address,undefined>)
    # GCC's -Wmaybe-uninitialized misfires under the sanitizers' instrumentation
    # (copies of Eigen fixed-size members inside std::optional); the plain build
    # keeps the warning.
    if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
      target_compile_options(${target} PRIVATE -Wno-maybe-uninitialized)
    endif()
  endif()
  # Coverage feedback for libFuzzer in every library a fuzz target links.
  if(SQUASHPOSE_FUZZ)
    target_compile_options(${target} PRIVATE -fsanitize=fuzzer-no-link)
  endif()
endfunction()

# squashpose_add_library(NAME
#   SOURCES <.cpp and private .h>...
#   PUBLIC_HEADERS <installed .h>...
#   PUBLIC_LIBS <targets users also need> PRIVATE_LIBS <implementation only>)
# Creates squashpose_NAME with the alias squashpose::NAME. Public headers are
# included as "NAME/header.h", from the source tree when building and from
# <prefix>/include/squashpose once installed; private headers are not installed.
function(squashpose_add_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_HEADERS;PUBLIC_LIBS;PRIVATE_LIBS" ${ARGN})
  set(target squashpose_${name})
  add_library(${target} STATIC ${ARG_SOURCES} ${ARG_PUBLIC_HEADERS})
  add_library(squashpose::${name} ALIAS ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${name} POSITION_INDEPENDENT_CODE ON)
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/squashpose>)
  target_link_libraries(${target} PUBLIC ${ARG_PUBLIC_LIBS} PRIVATE ${ARG_PRIVATE_LIBS})
  squashpose_target_options(${target})
  install(TARGETS ${target} EXPORT squashposeTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(FILES ${ARG_PUBLIC_HEADERS} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/squashpose/${name})
endfunction()
