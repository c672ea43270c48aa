# Verification suite: every test asserts a number against an independent value (closed form, exact
# geometry, brute-force oracle, Monte Carlo with a stated bound).
include(GoogleTest)

# demsph_add_test(NAME SOURCES... [LABELS l1 l2] [LONG regex] [PAPER regex]): one GTest executable, its tests
# discovered by ctest, each labelled by its name:
#  - a test of a suite whose name ends in "Slow" (ShearWaveSlow.X, or ShearWaveSlow/<type> for a typed suite)
#    is the longer variant of a default test (verification/slow_mode.hpp): label `slow` instead of LABELS;
#  - PAPER: the tests whose names match it run one of the paper's validation cases in full: label `paper`
#    instead of LABELS;
#  - LONG: the tests whose names match it get the label `long` too (a physics run of more than ~10 s in
#    Release: the sanitizer run leaves them out, README);
#  - the others get LABELS (default: `default`).
# So a source is compiled once, whatever labels its tests have.
function(demsph_add_test name)
  cmake_parse_arguments(ARG "" "LONG;PAPER" "SOURCES;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE demsph_geometry demsph_kernels demsph_warnings nlohmann_json::nlohmann_json
                                        GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/verification)
  target_compile_definitions(${name} PRIVATE DEMSPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  set(labels ${ARG_LABELS})
  if(NOT labels)
    set(labels default)
  endif()
  gtest_discover_tests(${name} TEST_LIST ${name}_tests DISCOVERY_TIMEOUT 60)
  # gtest_discover_tests(PROPERTIES LABELS a b) would keep only the first label, and labels by name need the
  # discovered names: set them in an include file of our own, read after the discovery file.
  set(rules "  set(l \"${labels}\")\n  if(t MATCHES \"^[A-Za-z0-9_]*Slow[./]\")\n    set(l slow)\n")
  if(ARG_PAPER)
    string(APPEND rules "  elseif(t MATCHES \"${ARG_PAPER}\")\n    set(l paper)\n")
  endif()
  string(APPEND rules "  endif()\n")
  if(ARG_LONG)
    string(APPEND rules "  if(t MATCHES \"${ARG_LONG}\")\n    list(APPEND l long)\n  endif()\n")
  endif()
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/${name}_labels.cmake
       "foreach(t IN LISTS ${name}_tests)\n${rules}  set_tests_properties(\"\${t}\" PROPERTIES LABELS \"\${l}\" ENVIRONMENT \"${DEMSPH_TEST_ENVIRONMENT}\")\nendforeach()\n")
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
add_subdirectory(yade)
add_subdirectory(variants)
