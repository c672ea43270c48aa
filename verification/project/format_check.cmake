# ctest format_check: every C++ source and header of the repository is as the committed .clang-format lays it
# out (`clang-format --dry-run --Werror`, which lists each difference). To mend a drift, run from the root:
#   clang-format -i $(git ls-files '*.cpp' '*.hpp')
# Arguments: -DSOURCE_DIR -DCLANG_FORMAT (the program; empty when configure did not find it).
cmake_minimum_required(VERSION 3.25)
if(NOT CLANG_FORMAT)
  message(FATAL_ERROR "clang-format was not found when the build was configured: README's command 1 installs it "
                      "(Debian package clang-format)")
endif()
file(GLOB_RECURSE files LIST_DIRECTORIES false RELATIVE ${SOURCE_DIR}
     ${SOURCE_DIR}/reference/*.cpp ${SOURCE_DIR}/reference/*.hpp ${SOURCE_DIR}/kernels/*.hpp
     ${SOURCE_DIR}/verification/*.cpp ${SOURCE_DIR}/verification/*.hpp ${SOURCE_DIR}/benchmarks/*.cpp
     ${SOURCE_DIR}/benchmarks/*.hpp)
list(LENGTH files n)
if(n LESS 100)
  message(FATAL_ERROR "found only ${n} C++ files under ${SOURCE_DIR}: is SOURCE_DIR the repository root?")
endif()
execute_process(COMMAND ${CLANG_FORMAT} --dry-run --Werror --style=file ${files} WORKING_DIRECTORY ${SOURCE_DIR}
                RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  string(REGEX MATCHALL "[^\n]*: error: code should be clang-formatted" drifted "${err}")
  set(names "")
  foreach(line IN LISTS drifted)
    string(REGEX REPLACE ":[0-9]+:[0-9]+: error: code should be clang-formatted" "" f "${line}")
    list(APPEND names ${f})
  endforeach()
  list(REMOVE_DUPLICATES names)
  list(LENGTH names nd)
  list(JOIN names "\n  " shown)
  message(FATAL_ERROR "${nd} of ${n} files differ from .clang-format:\n  ${shown}\n"
                      "mend with: clang-format -i $(git ls-files '*.cpp' '*.hpp')")
endif()
message("${n} files, all as .clang-format lays them out")
