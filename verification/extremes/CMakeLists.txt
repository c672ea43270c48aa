# Stability at the extremes (issue 7; label `extremes`): each case asserts a defined behaviour at the edge of
# a model's validity — it stays stable and accurate, or it stops with a diagnostic naming the step, the
# particle or body and the quantity — and never writes NaN. These executables are the short default subset
# (label `default` too); anything longer than a few seconds in Release, or than ~10 s under the sanitizers,
# gets the label `long` through LONG (the coupled runs are covered under the sanitizers by verification/coupling).
# Run them alone with `ctest --test-dir build -L extremes`.
function(demsph_extremes_test name source)
  cmake_parse_arguments(ARG "" "LONG" "" ${ARGN})
  demsph_add_test(${name} SOURCES ${source} LABELS default extremes LONG "${ARG_LONG}")
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/reference ${PROJECT_SOURCE_DIR}/verification/run)
endfunction()

# Geometry: nearly parallel planes, tiny faces, slivers, 30+ planes; vertex-on-face, edge-on-edge and
# zero-volume contacts through every detector.
demsph_extremes_test(extremes_geometry_test geometry_extremes_test.cpp LONG "^ManyPlanes[.]GeodesicSphere")
target_link_libraries(extremes_geometry_test PRIVATE demsph_dem)
# Coupling kernels: an SPH particle driven into a face, onto an edge and onto a vertex (|r_c| -> 0); many
# grains touching one SPH particle.
demsph_extremes_test(extremes_coupling_test coupling_extremes_test.cpp)
target_link_libraries(extremes_coupling_test PRIVATE demsph_dem)
# DEM: very stiff E with the automatic step, high-speed impacts, deep overlaps, the energy drift of a long
# undamped run, the step at 0.5x..2x its estimated limit, tunnelling.
demsph_extremes_test(extremes_dem_test dem_extremes_test.cpp
                     LONG "^DemExtremesEnergy[.]|TheImpactFailsOnlyFarAboveTheEstimatedLimit")
target_link_libraries(extremes_dem_test PRIVATE demsph_run)
# Fluid and coupled runs: Mach, B, viscosity and the step at their extremes; a plate faster than the fluid
# can respond; a grain crossing a periodic boundary.
demsph_extremes_test(extremes_fluid_test fluid_extremes_test.cpp
                     LONG "^ExtremeTimeStep[.]|NearlyInviscidFluidBlowsUp|APistonCompresses|AGrainCrossingAPeriodic|TheAutomaticStepShrinksWithTheSoundSpeed")
target_link_libraries(extremes_fluid_test PRIVATE demsph_run)
