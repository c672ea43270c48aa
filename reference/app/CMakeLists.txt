# The demsph command-line tool: build/bin/demsph.
add_executable(demsph main.cpp)
target_link_libraries(demsph PRIVATE demsph_cases demsph_run demsph_warnings)
target_compile_definitions(demsph PRIVATE DEMSPH_VERSION="${PROJECT_VERSION}")
set_target_properties(demsph PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
