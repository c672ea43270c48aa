# The project's own rules: the README's commands and .ci/run in step; the repository stands alone (no path
# outside it) and its reference data name their sources.
demsph_add_test(readme_commands_test SOURCES readme_commands_test.cpp)
demsph_add_test(repository_test SOURCES repository_test.cpp)
# The suites named *Slow and slowRun() (verification/slow_mode.hpp); its SlowModeSlow tests carry the label `slow`.
demsph_add_test(slow_mode_test SOURCES slow_mode_test.cpp)
# The installed package (issue 15): install into build/install_test, build verification/project/consumer against it
# with find_package(demsph), run it and the installed CLI. Not in the sanitizer build: its libraries need the
# sanitizer runtime, which an outside project does not link.
if(NOT DEMSPH_SANITIZE)
  add_test(NAME install_consumer
           COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                   -DWORK_DIR=${PROJECT_BINARY_DIR}/install_test -DCXX=${CMAKE_CXX_COMPILER}
                   -DLAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER} -P ${CMAKE_CURRENT_SOURCE_DIR}/install_test.cmake)
  set_tests_properties(install_consumer PROPERTIES LABELS default TIMEOUT 300)
endif()
# Every C++ file as .clang-format lays it out (issue 15): the test fails on a drift and names the files.
find_program(DEMSPH_CLANG_FORMAT NAMES clang-format clang-format-14)
add_test(NAME format_check
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DCLANG_FORMAT=${DEMSPH_CLANG_FORMAT}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/format_check.cmake)
set_tests_properties(format_check PROPERTIES LABELS default)
