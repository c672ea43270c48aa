# SPH–polyhedron coupling (kernels/coupling, reference/coupling): the wall laws against closed forms and
# quadrature, the coupling loop against brute force; the Couette and grain cases of the paper (couette_test:
# a short default variant, and the full cases of data/cases/paper in the suites *Paper, label `paper`;
# buoyancy_test: the buoyancy column, and its convergence in l under `paper`).
demsph_add_test(coupling_wall_test SOURCES wall_coupling_test.cpp)
demsph_add_test(coupling_dummy_particles_test SOURCES dummy_particles_test.cpp)
# Every wall coupling × smoothing kernel of the registry: a static plate under a fluid at pressure p (~0.1 s).
demsph_add_test(coupling_wall_properties_test SOURCES wall_coupling_properties_test.cpp)
target_include_directories(coupling_wall_properties_test PRIVATE ${PROJECT_SOURCE_DIR}/reference)
target_link_libraries(coupling_wall_properties_test PRIVATE demsph_dem)
target_include_directories(coupling_dummy_particles_test PRIVATE ${PROJECT_SOURCE_DIR}/reference)
target_link_libraries(coupling_dummy_particles_test PRIVATE demsph_dem)
target_include_directories(coupling_wall_test PRIVATE ${PROJECT_SOURCE_DIR}/reference)
target_link_libraries(coupling_wall_test PRIVATE demsph_dem)
# The paper-variant short run repeats the wall_integral one's code path (label `long`: not under the sanitizers).
demsph_add_test(coupling_couette_test SOURCES couette_test.cpp LONG "ThePapersCouplingIsBiasedHigh" PAPER "Paper[.]")
target_link_libraries(coupling_couette_test PRIVATE demsph_run)
# The grain in Couette flow: short runs in the default set (~3 s in Release), the paper's full cases (fixed and
# free grain, the settling grain: 30–40 s each) in GrainInCouettePaper, label `paper`.
demsph_add_test(coupling_grain_test SOURCES grain_test.cpp PAPER "^GrainInCouettePaper[.]")
target_link_libraries(coupling_grain_test PRIVATE demsph_run)
# A grain spinning in fluid at rest: the symmetric-stress torque term (exact) and Stokes' torque (the shipped
# case, 5 s in Release: label `long`).
demsph_add_test(coupling_rotating_grain_test SOURCES rotating_grain_test.cpp LONG "ItsTorqueIsStokesTorque")
target_link_libraries(coupling_rotating_grain_test PRIVATE demsph_run)
# The buoyancy column: 13 s in a Release build (label `long`: left out of the sanitizer run, see README).
demsph_add_test(coupling_buoyancy_test SOURCES buoyancy_test.cpp LABELS default long PAPER "^BuoyancyPaper[.]")
target_link_libraries(coupling_buoyancy_test PRIVATE demsph_run)
# The Stokes suite with the dummy-particle coupling (data/cases/stokes, docs/validation.md): R/l = 2 in the
# default set (every run 10–70 s in Release: label `long`), R/l = 4 and the observed order in StokesSuitePaper.
demsph_add_test(coupling_stokes_test SOURCES stokes_test.cpp LABELS default long PAPER "^StokesSuitePaper[.]")
target_link_libraries(coupling_stokes_test PRIVATE demsph_run)
# The fluid a dummy-particle case starts with: the count of the sites kept and their packing (the twelve
# placements: 13 s in Release, label `long`).
demsph_add_test(coupling_fluid_packing_test SOURCES fluid_packing_test.cpp LONG "TheFluidFillsTheBoxLessTheBodyAtAnyPlacement")
target_link_libraries(coupling_fluid_packing_test PRIVATE demsph_run)
# The power balance (the power_balance monitor): the shortened Couette with three wall couplings, the pair
# sum on a lattice, damped collisions (~10 s in Release; the Couette runs: label `long`).
demsph_add_test(coupling_power_balance_test SOURCES power_balance_test.cpp LONG "PowerBalanceCouette[.]")
target_link_libraries(coupling_power_balance_test PRIVATE demsph_run)
# The DEM sub-cycled inside the fluid's step (time.dem_subcycling) against one step for both: a grain
# translating over a plate and one colliding with it (~s in Release).
demsph_add_test(coupling_subcycling_test SOURCES subcycling_test.cpp)
target_link_libraries(coupling_subcycling_test PRIVATE demsph_run)
