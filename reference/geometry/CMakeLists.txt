add_library(demsph_geometry STATIC
  clip_mesh.cpp
  convex_polyhedron.cpp
  mass_properties.cpp
  overlap.cpp
  closest_point.cpp
  shapes.cpp
  shell_particles.cpp)
target_include_directories(demsph_geometry PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/reference>
                                      $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/demsph>)
target_link_libraries(demsph_geometry PUBLIC Eigen3::Eigen $<BUILD_INTERFACE:demsph_warnings>)
