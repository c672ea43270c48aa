# Case files: the JSON reader (paths and error messages), the case definition aggregates, the reader that
# builds them (case_parse: the sections; case_checks: the checks across fields and what `run` needs;
# monitor_table: the monitor types; case_build: shapes and initial velocities), the inspect report (mass
# properties and contacts of a case, as JSON; its pairs from the DEM's broad phase, hence demsph_dem), and the
# LIGGGHTS export of a fluid case (liggghts_export: a LIGGGHTS 3.8 input deck, docs/liggghts.md). Numbers go
# through io::formatNumber, hence demsph_io. The model section's names are checked against the variant
# registries of kernels/registry.hpp.
add_library(demsph_cases STATIC
  json_reader.cpp
  case_parse.cpp
  case_checks.cpp
  monitor_table.cpp
  case_build.cpp
  inspect_report.cpp
  liggghts_export.cpp
  slurry_generator.cpp)
target_include_directories(demsph_cases PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/reference>
                                      $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/demsph>)
target_link_libraries(demsph_cases PUBLIC demsph_geometry demsph_kernels nlohmann_json::nlohmann_json $<BUILD_INTERFACE:demsph_warnings>)
target_link_libraries(demsph_cases PRIVATE demsph_io demsph_dem)
