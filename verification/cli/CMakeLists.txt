# Case reading, the inspect report and the demsph command line.
demsph_add_test(case_reader_test SOURCES case_reader_test.cpp)
target_link_libraries(case_reader_test PRIVATE demsph_cases)
demsph_add_test(inspect_report_test SOURCES inspect_report_test.cpp)
target_link_libraries(inspect_report_test PRIVATE demsph_cases)

# End-to-end runs of build/bin/demsph (no gtest). run_cli.cmake runs the command and checks its exit code
# and a regular expression on stdout or stderr, so a test checks both (ctest's PASS_REGULAR_EXPRESSION alone
# would ignore the exit code).
function(demsph_add_cli_test name)
  cmake_parse_arguments(ARG "" "EXIT_CODE;STDOUT_REGEX;STDERR_REGEX" "ARGS" ${ARGN})
  string(REPLACE ";" "|" args "${ARG_ARGS}")
  add_test(NAME ${name}
           COMMAND ${CMAKE_COMMAND} -DDEMSPH=$<TARGET_FILE:demsph> "-DARGS=${args}" -DEXIT_CODE=${ARG_EXIT_CODE}
                   "-DSTDOUT_REGEX=${ARG_STDOUT_REGEX}" "-DSTDERR_REGEX=${ARG_STDERR_REGEX}"
                   -P ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/run_cli.cmake)
  set_tests_properties(${name} PROPERTIES LABELS default TIMEOUT 30 ENVIRONMENT "${DEMSPH_TEST_ENVIRONMENT}")
endfunction()

set(cases ${PROJECT_SOURCE_DIR}/data/cases)
demsph_add_cli_test(cli_inspect_grains ARGS inspect ${cases}/inspect_grains.json EXIT_CODE 0
                    STDOUT_REGEX "\"contacts\": \\[\n +{\n +\"bodies\": \\[\n +\"icosahedron\",\n +\"cube\"")
demsph_add_cli_test(cli_inspect_bad_case ARGS inspect ${cases}/bad/non_unit_quaternion.json EXIT_CODE 1
                    STDERR_REGEX "non_unit_quaternion\\.json: /bodies/0/orientation: expected a unit quaternion")
demsph_add_cli_test(cli_inspect_missing_file ARGS inspect ${cases}/no_such_case.json EXIT_CODE 2
                    STDERR_REGEX "no_such_case\\.json: no such file")
demsph_add_cli_test(cli_help ARGS --help EXIT_CODE 0 STDOUT_REGEX "Usage: demsph <command>.*inspect CASE\\.json")
demsph_add_cli_test(cli_version ARGS --version EXIT_CODE 0
                    STDOUT_REGEX "^demsph ${PROJECT_VERSION}\n$")
demsph_add_cli_test(cli_unknown_command ARGS frobnicate EXIT_CODE 2 STDERR_REGEX "unknown command 'frobnicate'")
# Hostile input to the JSON reader: nesting, NUL and trailing bytes, overflow and underflow, FIFOs and
# devices, the size limit, echoed keys cut.
demsph_add_test(hostile_input_test SOURCES hostile_input_test.cpp)
target_link_libraries(hostile_input_test PRIVATE demsph_cases)

# demsph generate slurry: the generated grains rebuilt and checked by exact overlap, the volume fraction, the
# same bytes for the same spec, the refusals; and the verb end to end.
demsph_add_test(slurry_generator_test SOURCES slurry_generator_test.cpp)
target_link_libraries(slurry_generator_test PRIVATE demsph_cases)
demsph_add_cli_test(cli_generate_slurry ARGS generate slurry ${PROJECT_SOURCE_DIR}/data/slurry/lapping_phi10.json
                    --out ${CMAKE_CURRENT_BINARY_DIR}/lapping_phi10_case.json EXIT_CODE 0
                    STDOUT_REGEX "^generate slurry: 20 grains; ")
demsph_add_cli_test(cli_generate_slurry_usage ARGS generate slurry EXIT_CODE 2
                    STDERR_REGEX "generate slurry: no spec file given")
