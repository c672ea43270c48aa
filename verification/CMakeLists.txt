# Verification suite: every test asserts a number against an independent value (closed form, exact
# geometry, brute-force oracle, Monte Carlo with a stated bound).
include(GoogleTest)

# demsph_add_test(NAME SOURCES... [LABELS l1 l2]): one GTest executable, its tests discovered by ctest.
function(demsph_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE demsph_geometry demsph_kernels demsph_warnings GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/verification)
  target_compile_definitions(${name} PRIVATE DEMSPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  set(labels ${ARG_LABELS})
  if(NOT labels)
    set(labels default)
  endif()
  gtest_discover_tests(${name} PROPERTIES LABELS "${labels}" DISCOVERY_TIMEOUT 60)
endfunction()

add_subdirectory(geometry)
add_subdirectory(cli)
add_subdirectory(project)
