# Output of a run: summary.json, series.csv and the VTK XML PolyData files with their .pvd collection.
# Every writer refuses a non-finite value (io::OutputError) instead of writing it.
add_library(demsph_io STATIC
  number_format.cpp
  summary.cpp
  series_csv.cpp
  vtk.cpp)
target_include_directories(demsph_io PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/reference>
                                      $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/demsph>)
target_link_libraries(demsph_io PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json $<BUILD_INTERFACE:demsph_warnings>)
