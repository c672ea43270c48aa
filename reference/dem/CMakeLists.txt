# The DEM of polyhedral bodies: rigid bodies and their integrator (rigid_body.hpp), the broad phase
# (broad_phase.cpp) and the contact loop (dem_solver.hpp, a template over the kernels/ detector, normal law and
# friction variants).
add_library(demsph_dem STATIC broad_phase.cpp)
target_include_directories(demsph_dem PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/reference>
                                      $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/demsph>)
target_link_libraries(demsph_dem PUBLIC demsph_geometry demsph_kernels $<BUILD_INTERFACE:demsph_warnings>)
