# Case files: the JSON reader (paths and error messages), the case definition aggregates, the reader that
# builds them, and the inspect report (mass properties and contacts of a case, as JSON). The model section's
# names are checked against the variant registries of kernels/registry.hpp.
add_library(demsph_cases STATIC
  json_reader.cpp
  case_reader.cpp
  inspect_report.cpp)
target_include_directories(demsph_cases PUBLIC ${PROJECT_SOURCE_DIR}/reference)
target_link_libraries(demsph_cases PUBLIC demsph_geometry demsph_kernels nlohmann_json::nlohmann_json demsph_warnings)
