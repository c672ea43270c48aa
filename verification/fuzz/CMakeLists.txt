# demsph_fuzz: seeded mutants of the shipped cases, studies and shapes through the demsph command line, as
# child processes with a time limit (fuzz_cli.cpp says what every run must do). The default run: 300
# mutants (about 40 s in Release on 2 cores); under the sanitizers 40, with a longer time limit and no
# address-space limit (AddressSanitizer reserves terabytes of shadow). demsph's own memory budget for run and
# study is 1 GiB (--max-memory), below the 4 GiB address space the children get. The longer variant, 3000
# other mutants (about 8 minutes), is labelled `fuzz` and `slow` (ctest -L fuzz; the sanitizer run skips it);
# it is registered only with -DDEMSPH_FUZZ_LONG=ON (README's command 2 stays within CI's time).
option(DEMSPH_FUZZ_LONG "register fuzz_cli_long, 3000 mutants of the CLI (about 8 minutes)" OFF)
add_executable(demsph_fuzz fuzz_cli.cpp json_mutator.cpp child_process.cpp)
target_link_libraries(demsph_fuzz PRIVATE nlohmann_json::nlohmann_json demsph_warnings)
target_include_directories(demsph_fuzz PRIVATE ${PROJECT_SOURCE_DIR}/verification)

if(DEMSPH_SANITIZE)
  set(fuzz_count 40)
  set(fuzz_limits --timeout 120 --memory-mb 0 --budget-gib 1)
else()
  set(fuzz_count 300)
  set(fuzz_limits --timeout 20 --memory-mb 4096 --budget-gib 1)
endif()
add_test(NAME fuzz_cli
         COMMAND demsph_fuzz --demsph $<TARGET_FILE:demsph> --data ${PROJECT_SOURCE_DIR}/data
                 --work ${CMAKE_CURRENT_BINARY_DIR}/fuzz_cli --seed 16 --count ${fuzz_count} ${fuzz_limits})
# COST: ctest -j starts it first (a fresh build has no timings yet), so that its minutes under the sanitizers
# overlap the other tests instead of running alone at the end (380 s of the sanitizer run's 518 s).
set_tests_properties(fuzz_cli PROPERTIES LABELS default TIMEOUT 1200 COST 10000)
if(DEMSPH_FUZZ_LONG)
  add_test(NAME fuzz_cli_long
           COMMAND demsph_fuzz --demsph $<TARGET_FILE:demsph> --data ${PROJECT_SOURCE_DIR}/data
                   --work ${CMAKE_CURRENT_BINARY_DIR}/fuzz_cli_long --seed 1616 --count 3000 ${fuzz_limits})
  set_tests_properties(fuzz_cli_long PROPERTIES LABELS "fuzz;slow" TIMEOUT 7200)
endif()
