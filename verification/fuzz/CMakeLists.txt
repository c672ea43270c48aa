# demsph_fuzz: seeded mutants of the shipped cases, studies and shapes through the demsph command line, as
# child processes with a time limit (fuzz_cli.cpp says what every run must do).
add_executable(demsph_fuzz fuzz_cli.cpp json_mutator.cpp child_process.cpp)
target_link_libraries(demsph_fuzz PRIVATE nlohmann_json::nlohmann_json demsph_warnings)
target_include_directories(demsph_fuzz PRIVATE ${PROJECT_SOURCE_DIR}/verification)

