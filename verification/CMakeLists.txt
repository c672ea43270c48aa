# Verification suite: every test asserts a number against an independent value (closed form, exact
# geometry, brute-force oracle, Monte Carlo with a stated bound).
include(GoogleTest)

# demsph_add_test(NAME SOURCES... [LABELS l1 l2]): one GTest executable, its tests discovered by ctest.
function(demsph_add_test name)
  # LONG: a regular expression; the executable's tests whose names match it get the label `long` too (a
  # physics run of more than ~10 s in Release: the sanitizer run leaves them out, README).
  cmake_parse_arguments(ARG "" "LONG" "SOURCES;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE demsph_geometry demsph_kernels demsph_warnings GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/verification)
  target_compile_definitions(${name} PRIVATE DEMSPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  set(labels ${ARG_LABELS})
  if(NOT labels)
    set(labels default)
  endif()
  # gtest_discover_tests(PROPERTIES LABELS a b) would keep only the first label: set them on the discovered
  # list in an include file of our own, read after the discovery file.
  # Without DEMSPH_BUILD_SLOW_TESTS a `slow` executable is declared (so that callers may still set its
  # properties) but neither built by default nor registered with ctest.
  if("slow" IN_LIST labels AND NOT DEMSPH_BUILD_SLOW_TESTS)
    set_target_properties(${name} PROPERTIES EXCLUDE_FROM_ALL TRUE)
    return()
  endif()
  # A `slow` twin of a default executable has the same gtest names: suffix them, or the labels (set by test
  # name below) of one would land on the other and `ctest -LE slow` would skip the default copies too.
  set(suffix "")
  if("slow" IN_LIST labels)
    set(suffix ".slow")
  endif()
  gtest_discover_tests(${name} TEST_LIST ${name}_tests TEST_SUFFIX "${suffix}" DISCOVERY_TIMEOUT 60)
  set(long_rule "")
  if(ARG_LONG)
    set(long_rule "  if(t MATCHES \"${ARG_LONG}\")\n    set_tests_properties(\"\${t}\" PROPERTIES LABELS \"${labels};long\")\n  endif()\n")
  endif()
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/${name}_labels.cmake
       "foreach(t IN LISTS ${name}_tests)\n  set_tests_properties(\"\${t}\" PROPERTIES LABELS \"${labels}\")\n${long_rule}endforeach()\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${CMAKE_CURRENT_BINARY_DIR}/${name}_labels.cmake)
endfunction()

add_subdirectory(geometry)
add_subdirectory(cli)
add_subdirectory(project)
add_subdirectory(sph)
add_subdirectory(sph_physics)
add_subdirectory(run)
add_subdirectory(dem)
add_subdirectory(analytic)
add_subdirectory(coupling)
add_subdirectory(liggghts)
add_subdirectory(extremes)
add_subdirectory(fuzz)
